/**
 * Headless runner: `npm run -s simulate -- SCENARIO.json [--out track.csv] [--every 1] [--duration S]
 * [--events events.csv] [--allow-long]` writes the track CSV (stdout without --out) and, with --events,
 * the traffic events (CPA alarms, collisions, groundings, avoidance decisions; io/eventsCsv.ts). The bundled coastline
 * (land-10m) is always loaded: a ship starting on land is refused, groundings are detected.
 * The track is streamed as it runs, so memory stays flat however
 * long the run. A run above MAX_SHIP_STEPS is refused with the numbers unless --allow-long; a run
 * that takes more than 2 s says how far it is and how long it has left on stderr; Ctrl-C stops it
 * and says where (with --out, the rows so far are kept in OUT.partial). Errors go to stderr with
 * exit code 2 and nothing is written. Outputs never destroy what is at their path (outputFile.ts: the
 * input or the other output is refused, a FIFO or device is written through). Same sim/ code as the page.
 */
import { eventsCsv, mergedEvents } from '../io/eventsCsv';
import { TrackCsvRun, stepsPerRow } from '../io/trackCsv';
import { EncounterMonitor } from '../sim/traffic/encounters';
import { runSizeIssue, shipSteps } from '../io/runSize';
import { UsageError, numberFlag, parseArgs } from './args';
import { readScenarioFile, runCliAsync } from './cliCommon';
import { landIndex10m } from './landIndexNode';
import { checkOutputsApart, inputIdentity, openOutput, outputTarget, writeOutput } from './outputFile';

const USAGE =
  'usage: npm run -s simulate -- SCENARIO.json [--out track.csv] [--every 1] [--duration S] [--events events.csv] [--allow-long]';

/** Ship-steps per slice between looks at the event loop (Ctrl-C, output drain): ~50 ms of work. */
const SLICE_SHIP_STEPS = 20_000;
const PROGRESS_EVERY_MS = 2000;
const CHUNK_CHARS = 1 << 16;

const sec = (ms: number) => `${Math.round(ms / 1000)} s`;

async function main(argv: readonly string[]): Promise<number> {
  return runCliAsync('simulate', USAGE, async () => {
    const args = parseArgs(argv, ['out', 'every', 'duration', 'events'], ['help', 'allow-long']);
    if (args.flags.has('help')) {
      process.stdout.write(USAGE + '\n');
      return 0;
    }
    if (args.positional.length !== 1) throw new UsageError('give exactly one scenario file');
    const input = args.positional[0];
    const scenario = readScenarioFile(input);
    const outFile = args.flags.get('out');
    const eventsFile = args.flags.get('events');
    const outTarget = typeof outFile === 'string' ? outputTarget('--out', outFile) : null;
    const eventsTarget = typeof eventsFile === 'string' ? outputTarget('--events', eventsFile) : null;
    checkOutputsApart(
      { path: input, ...inputIdentity(input) },
      [outTarget, eventsTarget].filter((t) => t !== null),
    );
    const everyS = numberFlag(args, 'every') ?? 1;
    const durationFlag = numberFlag(args, 'duration');
    const durationS = durationFlag ?? scenario.durationS;
    if (durationS === undefined) throw new UsageError('the scenario has no durationS: give --duration S');
    if (!(durationS > 0)) throw new UsageError(`--duration: must be > 0 (got ${durationS})`);
    if (durationS < scenario.dtS)
      // the file's durationS is held to the same by the loader (io/scenarioRules.ts)
      throw new UsageError(
        `--duration: must be at least one step, dtS = ${scenario.dtS} s (shorter, the run is only its t = 0 row) (got ${durationS})`,
      );
    stepsPerRow(everyS, scenario.dtS); // validate before any output
    const land = landIndex10m();
    const monitor = eventsTarget ? new EncounterMonitor(scenario.encounters, { land }) : null;
    if (monitor) {
      try {
        // A file's own checkEveryS is held to whole steps by the loader; this catches the default (1 s) at an odd dtS.
        monitor.stepsPerCheck(scenario.dtS);
      } catch (e) {
        throw new UsageError(`encounters.${(e as Error).message}`);
      }
    }
    const run = new TrackCsvRun(scenario, durationS, everyS, {
      land,
      afterStep: monitor ? (w) => monitor.afterStep(w) : undefined,
    });
    // Generated traffic counts: the limit is on the ships that actually run.
    const ships = run.world.shipCount;
    const field = durationFlag === undefined ? 'durationS' : '--duration';
    const tooLong = runSizeIssue(durationS, scenario.dtS, ships, field, 'pass --allow-long');
    if (tooLong && !args.flags.has('allow-long')) throw new UsageError(tooLong);
    if (tooLong)
      process.stderr.write(
        `simulate: --allow-long: ${shipSteps(durationS, scenario.dtS, ships).toExponential(2)} ship-steps, above the usual limit; progress follows here every ${PROGRESS_EVERY_MS / 1000} s\n`,
      );

    const out = outTarget ? openOutput(outTarget) : null;
    const sink = out ? out.stream : process.stdout;
    const partial = outTarget?.partial ?? null;
    let broken: Error | null = null;
    let wake: (() => void) | null = null; // resolves the wait for 'drain' (or an error)
    sink.on('error', (e) => {
      broken = e;
      wake?.();
    });
    sink.on('drain', () => wake?.());

    let buf = '';
    const push = (line: string) => {
      buf += line + '\n';
    };
    const flush = async () => {
      if (buf === '') return;
      const ok = sink.write(buf);
      buf = '';
      if (!ok && !broken) await new Promise<void>((r) => (wake = r));
      wake = null;
    };

    let interrupted = false;
    const onSigint = () => (interrupted = true);
    process.on('SIGINT', onSigint);
    const t0 = Date.now();
    let lastProgress = t0;
    const slice = Math.max(1, Math.floor(SLICE_SHIP_STEPS / ships));
    try {
      run.start(push);
      while (!run.done && !interrupted && !broken) {
        run.advance(slice, push);
        if (buf.length >= CHUNK_CHARS) await flush();
        await new Promise<void>((r) => setImmediate(r)); // lets Ctrl-C and the output in
        const now = Date.now();
        if (now - lastProgress >= PROGRESS_EVERY_MS) {
          lastProgress = now;
          const f = run.stepsDone / run.totalSteps;
          process.stderr.write(
            `simulate: ${(100 * f).toFixed(1)}% (t = ${(run.stepsDone * scenario.dtS).toFixed(0)} of ${durationS} s), ${sec(now - t0)} so far, about ${sec(((now - t0) * (1 - f)) / f)} left\n`,
          );
        }
      }
      await flush();
    } catch (e) {
      out?.abort();
      throw e;
    } finally {
      process.off('SIGINT', onSigint);
    }
    if (broken) {
      if ((broken as NodeJS.ErrnoException).code === 'EPIPE') return 0; // e.g. `| head`: the reader has all it wants
      out?.abort();
      throw broken;
    }
    if (interrupted) {
      await out?.close();
      const at = `t = ${(run.stepsDone * scenario.dtS).toFixed(3)} s of ${durationS} s`;
      process.stderr.write(
        `simulate: interrupted at ${at}; ${partial ? `the rows up to then are in ${partial}` : 'the rows up to then were written'}\n`,
      );
      return 130;
    }
    if (monitor && eventsTarget)
      writeOutput(
        eventsTarget,
        eventsCsv(mergedEvents(monitor.log, run.world.avoidanceLog()), (i) => run.world.spec(i).name),
      );
    await out?.commit();
    return 0;
  });
}

process.exitCode = await main(process.argv.slice(2));
