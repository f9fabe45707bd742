/**
 * Web worker: the page's encounter monitor (sim/traffic/encounters.ts, pure) off the main thread.
 * It keeps one EncounterMonitor per run (alarm and collision state live here), answers each check
 * with the per-ship nearest CPA/TCPA/other and the check's new events (stamped with the check's
 * simulated time), and hands the kinematics buffers back for the next check.
 *
 * It also gets the coastline index for groundings (land-10m, the finest level the offline map has,
 * built in a worker of its own — encounterLandWorker.ts, ~1–2 s, never on the main thread nor in
 * the way of the checks) and answers "which ships start on land?" with the CLI's own messages
 * (io/trafficScenario.ts shipsOnLand).
 * Protocol: encounterProtocol.ts.
 */
import { EncounterMonitor, type TrafficEvent } from '../../sim/traffic/encounters';
import { ShipKinematics } from '../../sim/traffic/kinematics';
import { LandIndex, type LandIndexParts } from '../../sim/traffic/landIndex';
import { shipsOnLand } from '../../io/trafficScenario';
import { buffersOf, type FromWorker, type KinematicsBuffers, type ToWorker } from './encounterProtocol';

/**
 * Events sent per check at most: every collision and grounding, then cpa_alarms up to this (a
 * first check of 5 000 ships packed in 30 km² finds ~270 000 alarms; the page lists 200).
 */
const MAX_EVENTS_SENT = 2000;

let monitor = new EncounterMonitor({}, { recordPairs: false });
let runId = -1;
let land: LandIndex | null = null;
/** Settles once the land index is built (true) or failed (false). */
let landDone: Promise<boolean> = Promise.resolve(false);
let landStarted = false;
const kin = new ShipKinematics();

function post(msg: FromWorker, transfer: Transferable[] = []): void {
  self.postMessage(msg, { transfer });
}

/** The land index, built in a worker of its own (encounterLandWorker.ts): checks go on meanwhile. */
function buildLand(url: string): Promise<boolean> {
  const t0 = performance.now();
  const done = (ok: boolean, error?: string) => {
    // the page gets a copy of the index (structured clone, a few MB once): it generates traffic with it
    const parts = ok && land ? land.toParts() : undefined;
    post({
      type: 'landReady',
      ok,
      error,
      edges: land?.edgeCount ?? 0,
      buildMs: performance.now() - t0,
      parts,
    });
    return ok;
  };
  return new Promise<boolean>((resolve) => {
    let builder: Worker;
    try {
      builder = new Worker(new URL('./encounterLandWorker.ts', import.meta.url), { type: 'module' });
    } catch (e) {
      resolve(done(false, e instanceof Error ? e.message : String(e)));
      return;
    }
    builder.onmessage = (ev: MessageEvent<{ parts?: LandIndexParts; error?: string }>) => {
      builder.terminate();
      if (!ev.data.parts) return resolve(done(false, ev.data.error ?? 'land index build failed'));
      land = LandIndex.fromParts(ev.data.parts);
      monitor.setLand(land);
      resolve(done(true));
    };
    builder.onerror = (ev) => {
      builder.terminate();
      resolve(done(false, ev.message || 'land index worker failed'));
    };
    builder.postMessage({ url });
  });
}

/** ShipKinematics over the received buffers (no copy). */
function adopt(b: KinematicsBuffers, count: number): ShipKinematics {
  kin.latRad = b.latRad;
  kin.lngRad = b.lngRad;
  kin.vNorth = b.vNorth;
  kin.vEast = b.vEast;
  kin.headingRad = b.headingRad;
  kin.lengthM = b.lengthM;
  kin.breadthM = b.breadthM;
  kin.own = b.own;
  kin.count = count;
  return kin;
}

/** Every collision and grounding, and the first cpa_alarms up to MAX_EVENTS_SENT, in order. */
function trimmed(events: TrafficEvent[]): TrafficEvent[] {
  let room = MAX_EVENTS_SENT - events.filter((e) => e.kind !== 'cpa_alarm').length;
  return events.filter((e) => e.kind !== 'cpa_alarm' || room-- > 0);
}

self.onmessage = (ev: MessageEvent<ToWorker>) => {
  const m = ev.data;
  switch (m.type) {
    case 'land':
      if (!landStarted) {
        landStarted = true;
        landDone = buildLand(m.url);
      }
      return;
    case 'run':
      runId = m.runId;
      monitor = new EncounterMonitor(m.settings, { land, recordPairs: false });
      return;
    case 'check': {
      const t0 = performance.now();
      try {
        if (m.runId !== runId) throw new Error(`check of run ${m.runId}, monitor of run ${runId}`);
        const all = monitor.check(adopt(m.kin, m.count), m.tS);
        monitor.log.length = 0; // the page keeps its own (bounded) list
        const events = all.length > MAX_EVENTS_SENT ? trimmed(all) : all;
        const n = m.count;
        const nearestCpaM = monitor.nearestCpaM.slice(0, n);
        const nearestTcpaS = monitor.nearestTcpaS.slice(0, n);
        const nearestOther = monitor.nearestOther.slice(0, n);
        post(
          {
            type: 'checked',
            runId: m.runId,
            tS: m.tS,
            count: n,
            kin: m.kin,
            nearestCpaM,
            nearestTcpaS,
            nearestOther,
            events,
            moreAlarms: all.length - events.length,
            checkMs: performance.now() - t0,
          },
          [...buffersOf(m.kin), nearestCpaM.buffer, nearestTcpaS.buffer, nearestOther.buffer],
        );
      } catch (e) {
        post({ type: 'failed', runId: m.runId, error: e instanceof Error ? e.message : String(e) });
        // the buffers go back all the same, so the page can check again
        post(
          {
            type: 'checked',
            runId: -1,
            tS: m.tS,
            count: 0,
            kin: m.kin,
            nearestCpaM: new Float64Array(0),
            nearestTcpaS: new Float64Array(0),
            nearestOther: new Int32Array(0),
            events: [],
            moreAlarms: 0,
            checkMs: 0,
          },
          buffersOf(m.kin),
        );
      }
      return;
    }
    case 'startsOnLand':
      void landDone.then((ok) => {
        const issues = ok && land ? shipsOnLand(m.ships, land, m.fileShips) : null;
        post({ type: 'onLand', queryId: m.queryId, issues });
      });
      return;
  }
};
