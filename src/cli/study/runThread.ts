/**
 * A study worker thread: given the loaded study once (workerData), runs the runs it is sent, one
 * at a time, and answers each with its result (or the problem that stopped it), reporting
 * ship-steps done on the way for the progress bar. The coastline is loaded once per thread.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { ScenarioError } from '../../io/scenario';
import { StudyError, type LoadedStudy } from '../../io/study/studyFile';
import { runStudyRun } from '../../io/study/studyRun';
import { landIndex10m } from '../landIndexNode';
import type { FromThread, ToThread } from './threadProtocol';

const study = (workerData as { study: LoadedStudy }).study;
const port = parentPort!;
const land = landIndex10m();
const send = (m: FromThread) => port.postMessage(m);

port.on('message', (m: ToThread) => {
  try {
    const result = runStudyRun(study, m.variant, m.run, land, (shipSteps) =>
      send({ type: 'steps', shipSteps }),
    );
    send({ type: 'result', result });
  } catch (e) {
    const issues =
      e instanceof StudyError || e instanceof ScenarioError ? [...e.issues] : [(e as Error).message];
    send({ type: 'failed', variant: m.variant, run: m.run, issues });
  }
});
send({ type: 'ready' });
