/**
 * The page side of trials, ghosts and identification, in Node: a trial driven live through
 * frames of any size gives the CLI runner's metrics exactly; ghosts get the own ship's commands;
 * the results table rows and map markers; the K′/T′ fit of a recorded Nomoto run.
 */
import { describe, expect, it } from 'vitest';
import {
  commandTargets,
  ghostNote,
  ghostShipFor,
  queuedShip,
  shipFromForm,
} from '../../../../src/app/form/formScenario';
import {
  LiveTrial,
  describeTrial,
  planFor,
  type LiveTrialResult,
  type TrialRequest,
} from '../../../../src/app/trials/liveTrial';
import { fitRecord } from '../../../../src/app/trials/ktFit';
import { buildWorld, toShipSpec, validateScenario } from '../../../../src/io/scenario';
import { runTurningTrial, runZigzagTrial, appendSample, emptyTrack } from '../../../../src/sim/trials/index';
import type { ScenarioShip } from '../../../../src/io/scenario';
import type { FieldValues } from '../../../../src/ui/form/fieldDefs';
import { FIELD_DEFS } from '../../../../src/ui/form/fieldDefs';
import { imoSummary, resultRows, turningRows, zigzagRows } from '../../../../src/ui/trials/trialResults';
import { trialAnnotations } from '../../../../src/app/trials/trialMap';
import { sphericalGeodesy } from '../../../../src/geo/spherical';
import { World } from '../../../../src/sim/world/world';
import { IDX_U } from '../../../../src/sim/models/mmg';

const defaults = Object.fromEntries(FIELD_DEFS.map((d) => [d.id, d.defaultValue])) as unknown as FieldValues;
const mmgForm: FieldValues = { ...defaults, model: { type: 'mmg', preset: 'KVLCC2' } };

function scenario(ships: ScenarioShip[]) {
  return validateScenario({ version: 1, dtS: 0.05, ships });
}

/**
 * Drives a LiveTrial step by step: observe at t = 0, then after every step. (Frames of any size
 * through the page's real loop and controller: controller.test.ts.)
 */
function liveRun(ships: ScenarioShip[], req: TrialRequest) {
  const s = scenario(ships);
  const world = buildWorld(s);
  const targets = commandTargets(s.ships);
  const track = emptyTrack();
  const trial = new LiveTrial(
    world,
    req,
    planFor(world.spec(0), req),
    (rad) => {
      for (const i of targets) world.setRudderCommand(i, rad);
    },
    track,
  );
  appendSample(track, world, 0);
  let done = trial.observe();
  while (!done) {
    world.step();
    appendSample(track, world, 0);
    done = trial.observe();
  }
  return { world, trial, scenario: s };
}

describe('form ship, ghost and command fan-out', () => {
  it('builds a Nomoto own ship, and an MMG KVLCC2 ghost with the same start and schedule', () => {
    const own = shipFromForm(defaults, [{ atS: 0, deg: 35 }]);
    expect(own.model).toEqual({ type: 'nomoto', kPrime: 1.4, tPrime: 2.9 });
    const g = ghostShipFor(own, defaults);
    expect([g.role, g.ghostOf]).toEqual(['own', 0]);
    expect(g.model).toEqual({ type: 'mmg', preset: 'KVLCC2' });
    expect([g.lengthM, g.breadthM]).toEqual([320, 58]);
    expect(g.start).toEqual(own.start);
    expect(g.rudderCommands).toEqual(own.rudderCommands);
    expect(() => scenario([own, g])).not.toThrow();
  });

  it('gives an MMG own ship a Nomoto ghost with the form’s K′/T′', () => {
    const own = shipFromForm(mmgForm, []);
    expect(own.model).toEqual({ type: 'mmg', preset: 'KVLCC2' });
    const g = ghostShipFor(own, mmgForm);
    expect(g.model).toEqual({ type: 'nomoto', kPrime: 1.4, tPrime: 2.9 });
    expect(g.lengthM).toBe(320);
  });

  it('says when the MMG ghost is not the own ship’s size', () => {
    expect(ghostNote({ lengthM: 320, breadthM: 58 })).toMatch(/same L and B/);
    expect(ghostNote({ lengthM: 150, breadthM: 25 })).toMatch(/not your ship's size/);
  });

  it('fans the user’s commands out to the own ships (the ship and its ghost), never to traffic', () => {
    const own = shipFromForm(defaults, []);
    const queued = queuedShip(ghostShipFor(own, defaults), 'Ship 3');
    expect([queued.role, queued.ghostOf]).toEqual(['own', undefined]);
    const other = { ...queued, role: 'traffic' as const };
    expect(commandTargets([own, ghostShipFor(own, defaults), other, queued])).toEqual([0, 1, 3]);
    expect(commandTargets([own, other])).toEqual([0]);
    // The role decides, never the name; a ship with no role is an own ship (old files).
    expect(commandTargets([own, { ...other, name: 'Ghost: MMG KVLCC2' }])).toEqual([0]);
    expect(commandTargets([{}, { role: 'traffic' }, {}])).toEqual([0, 2]);
  });
});

describe('a trial driven live through the page loop', () => {
  const nomoto = shipFromForm(defaults, []);
  const kvlcc2 = shipFromForm(mmgForm, []);

  it('turning 35° (MMG KVLCC2): the CLI runner’s metrics exactly', () => {
    const req: TrialRequest = { kind: 'turning', rudderDeg: 35 };
    const { trial } = liveRun([kvlcc2], req);
    const cli = runTurningTrial(toShipSpec(scenario([kvlcc2]).ships[0]), { rudderDeg: 35 });
    expect(trial.metrics()).toEqual(cli.metrics);
    expect(trial.finishedTrack()).toEqual(cli.track);
  });

  it('zig-zag 10/10 to port (Nomoto): the CLI runner’s metrics exactly', () => {
    const req: TrialRequest = { kind: 'zigzag', rudderDeg: 10, switchDeg: 10, firstSide: -1 };
    const { trial } = liveRun([nomoto], req);
    const cli = runZigzagTrial(toShipSpec(scenario([nomoto]).ships[0]), {
      rudderDeg: 10,
      switchDeg: 10,
      firstSide: -1,
    });
    expect(trial.metrics()).toEqual(cli.metrics);
    expect(trial.commands).toEqual(cli.commands);
  });

  it('a ghost receives the helmsman’s commands too', () => {
    const ghost = ghostShipFor(nomoto, defaults);
    const req: TrialRequest = { kind: 'zigzag', rudderDeg: 20, switchDeg: 20, firstSide: 1 };
    const { world } = liveRun([nomoto, ghost], req);
    const own = world.commandHistory(0);
    const g = world.commandHistory(1);
    expect(own.length).toBeGreaterThanOrEqual(6);
    expect(g).toEqual(own);
  });

  it('describes the trial in words', () => {
    expect(describeTrial({ kind: 'turning', rudderDeg: -35 })).toBe('turning circle, 35° port');
    expect(describeTrial({ kind: 'zigzag', rudderDeg: 10, switchDeg: 10, firstSide: 1 })).toBe(
      'zig-zag 10°/10°, first rudder to starboard',
    );
  });
});

describe('results table rows and map markers', () => {
  const kvlcc2 = shipFromForm(mmgForm, []);
  const start = { latDeg: 22.2, lngDeg: 91.8, headingDeg: 0 };
  /** What the results panel and the map get of a finished `trial` of the KVLCC2 from `start`. */
  const resultOf = (trial: LiveTrial, metrics: LiveTrialResult['metrics']): LiveTrialResult => ({
    request: trial.request,
    metrics,
    track: trial.track,
    commands: trial.commands,
    start,
    lengthM: 320,
    ship: kvlcc2,
    dtS: 0.05,
  });

  it('turning: advance and tactical diameter in m and L with the IMO limit and pass', () => {
    const { trial } = liveRun([kvlcc2], { kind: 'turning', rudderDeg: 35 });
    const m = trial.metrics();
    if (m.trial !== 'turning') throw new Error('turning expected');
    const rows = turningRows(m);
    const adv = rows.find((r) => r.quantity.startsWith('Advance'))!;
    expect(adv.value).toBe(`${m.advanceM!.toFixed(0)} m (${(m.advanceM! / 320).toFixed(2)} L)`);
    expect(adv.limit).toBe('≤ 1440 m (4.5 L)');
    expect(adv.pass).toBe(true);
    const td = rows.find((r) => r.quantity.startsWith('Tactical diameter'))!;
    expect(td.limit).toBe('≤ 1600 m (5 L)');
    expect(td.pass).toBe(true);
    expect(rows.find((r) => r.quantity === 'Speed loss in the turn')!.value).toMatch(/^\d+\.\d %$/);
    expect(imoSummary(m.imo)).toBe('IMO MSC.137(76): all 2 criteria pass.');

    const result = resultOf(trial, m);
    expect(resultRows(result)).toEqual(rows);
    const ann = trialAnnotations(result);
    expect(ann.map((a) => a.label)).toEqual([
      'Rudder execute',
      `Advance ${m.advanceM!.toFixed(0)} m`,
      `Transfer ${m.transferM!.toFixed(0)} m`,
      `Tactical diameter ${m.tacticalDiameterM!.toFixed(0)} m`,
    ]);
    // The advance foot lies on the approach course (north) at the advance's distance.
    const foot = ann[1];
    expect(foot.lngDeg).toBeCloseTo(91.8, 9);
    const d = sphericalGeodesy.computeDistanceBetween(
      { lat: 22.2, lng: 91.8 },
      { lat: foot.latDeg, lng: foot.lngDeg },
    );
    expect(d).toBeCloseTo(m.advanceM!, 6);
    // The 180° point is the tactical diameter across the approach course (east, starboard turn).
    const p180 = ann[3];
    const across = sphericalGeodesy.computeDistanceBetween(
      { lat: p180.latDeg, lng: 91.8 },
      { lat: p180.latDeg, lng: p180.lngDeg },
    );
    expect(across).toBeCloseTo(m.tacticalDiameterM!, 0);
  });

  it('zig-zag 10/10: overshoots with their L/V-dependent limits, reversal markers', () => {
    const req: TrialRequest = { kind: 'zigzag', rudderDeg: 10, switchDeg: 10, firstSide: 1 };
    const { trial } = liveRun([kvlcc2], req);
    const m = trial.metrics();
    if (m.trial !== 'zigzag') throw new Error('zigzag expected');
    const rows = zigzagRows(m);
    const first = rows.find((r) => r.quantity === 'First overshoot angle')!;
    expect(first.value).toBe(`${m.firstOvershootDeg!.toFixed(2)}°`);
    expect(first.limit).toBe('≤ 20°'); // L/V = 40 s ≥ 30 s
    expect(rows.find((r) => r.quantity === 'Second overshoot angle')!.limit).toBe('≤ 40°');
    expect(rows.find((r) => r.quantity === 'Distance run to first switch')!.limit).toBe('≤ 800 m (2.5 L)');
    const ann = trialAnnotations(resultOf(trial, m));
    expect(ann.filter((a) => /^\d(nd|rd|th) execute, \d+ s$/.test(a.label))).toHaveLength(4);
    expect(ann.at(-1)!.label).toBe(`1st overshoot ${m.firstOvershootDeg!.toFixed(1)}°`);
  });

  it('a custom zig-zag has no IMO limits, and says so', () => {
    expect(imoSummary([])).toMatch(/sets no limits/);
  });
});

describe('K′/T′ fit of a recorded run', () => {
  it('recovers K′ 1.4 and T′ 2.9 from a recorded Nomoto run with a live rudder change', () => {
    const s = scenario([shipFromForm(defaults, [{ atS: 0, deg: 35 }])]);
    const world: World = buildWorld(s);
    const track = emptyTrack();
    appendSample(track, world, 0);
    for (let k = 0; k < 6000; k++) {
      if (k === 3000) world.setRudderCommand(0, (-20 * Math.PI) / 180);
      world.step();
      appendSample(track, world, 0);
    }
    const f = fitRecord(track, 320);
    expect(Math.abs(f.fit.kPrime / 1.4 - 1)).toBeLessThan(1e-3);
    expect(Math.abs(f.fit.tPrime / 2.9 - 1)).toBeLessThan(1e-3);
    expect(f.maxTrackErrorM).toBeLessThan(1);
    expect(f.overlay.tS.length).toBeLessThanOrEqual(400);
    expect(f.durationS).toBeCloseTo(300, 9);
  });

  it('refuses a record that is too short', () => {
    expect(() => fitRecord(emptyTrack(), 320)).toThrow(/at least 10 samples/);
  });
});

describe('map view for a finished trial', () => {
  it('centres on the track and zooms so that it fits with a margin', async () => {
    const { viewForTrack } = await import('../../../../src/app/trials/trialMap');
    const track = emptyTrack();
    // A 1 km circle east of the start.
    for (let k = 0; k <= 360; k++) {
      const a = (k * Math.PI) / 180;
      track.northM.push(500 * Math.sin(a));
      track.eastM.push(500 - 500 * Math.cos(a));
    }
    const v = viewForTrack(track, { latDeg: 0, lngDeg: 0 }, 500, 500);
    expect(v.center.lat).toBeCloseTo(0, 9);
    expect(v.center.lng * 111_319.49).toBeCloseTo(500, -1);
    const mPerPx = 156543.03392 / 2 ** v.zoom;
    expect(1000 * 1.6).toBeLessThanOrEqual(mPerPx * 500 + 1e-9);
    expect(1000 * 1.6).toBeGreaterThan((mPerPx / 2) * 500);
  });
});

describe('stopping trial on the page', () => {
  it('stops on the headway of the running ship with its drift (U·cos β = u), not its speed through the water', () => {
    const s = scenario([shipFromForm(mmgForm, [])]);
    const world = buildWorld(s);
    // a hard turn first: the trial starts with the ship drifting well off its heading
    world.setRudderCommand(0, (35 * Math.PI) / 180);
    world.steps(Math.round(120 / world.dtS));
    const plan = planFor(world.spec(0), { kind: 'stopping' });
    const seen: { headway: number; u: number; speed: number }[] = [];
    const recording = {
      ...plan,
      stop: (tS: number, dPsi: number, headway: number) => {
        seen.push({ headway, u: world.state(0)[IDX_U], speed: world.speedThroughWaterMps(0) });
        return plan.stop(tS, dPsi, headway);
      },
    };
    const track = emptyTrack();
    const trial = new LiveTrial(
      world,
      { kind: 'stopping' },
      recording,
      () => {},
      track,
      undefined,
      (o) => world.setEngineOrder(0, o),
    );
    for (let k = 0; k < 200 && !trial.observe(); k++) world.step();
    expect(seen.length).toBeGreaterThan(100);
    expect(seen[0].speed - seen[0].headway).toBeGreaterThan(0.01);
    for (const x of seen) expect(x.headway).toBeCloseTo(x.u, 9);
  });

  it('driven live (Full Astern through the engine path) it gives the CLI runner’s metrics exactly; rows and markers', async () => {
    const { runStoppingTrial } = await import('../../../../src/sim/trials/index');
    const { stoppingRows } = await import('../../../../src/ui/trials/trialResults');
    const own = shipFromForm(mmgForm, []);
    const s = scenario([own]);
    const world = buildWorld(s);
    const track = emptyTrack();
    const req: TrialRequest = { kind: 'stopping' };
    const orders: string[] = [];
    const trial = new LiveTrial(
      world,
      req,
      planFor(world.spec(0), req),
      (rad) => world.setRudderCommand(0, rad),
      track,
      undefined,
      (o) => {
        orders.push(o);
        world.setEngineOrder(0, o);
      },
    );
    appendSample(track, world, 0);
    while (!trial.observe()) {
      world.step();
      appendSample(track, world, 0);
    }
    expect(orders).toEqual(['full_astern']);
    const cli = runStoppingTrial(toShipSpec(s.ships[0]), { dtS: 0.05 }).metrics;
    expect(trial.metrics()).toEqual(cli);
    expect(describeTrial(req)).toBe('stopping trial, Full Ahead to Full Astern');
    const rows = stoppingRows(cli as never);
    const reach = rows.find((r) => r.quantity === 'Track reach')!;
    expect(reach.pass).toBe(true);
    expect(reach.limit).toBe('≤ 4800 m (15 L)');
    const marks = trialAnnotations(
      {
        request: req,
        metrics: trial.metrics(),
        track: trial.finishedTrack(),
        commands: [],
        start: { ...own.start },
        lengthM: 320,
        ship: own,
        dtS: 0.05,
      },
      sphericalGeodesy,
    );
    expect(marks.map((m) => m.label)).toEqual([
      'Full Astern',
      `Dead in water: track reach ${(cli as { trackReachM: number }).trackReachM.toFixed(0)} m`,
    ]);
    expect(() => planFor(toShipSpec(shipFromForm(defaults, [])), req)).toThrow(
      /astern is not modelled for Nomoto/,
    );
  });
});

describe('trials in an environment on the page', () => {
  it('a turning circle in a 2 kn current (the page’s scenario with its environment) gives the CLI’s drifted metrics', async () => {
    const { toWorldEnvironment } = await import('../../../../src/io/scenario');
    const own = shipFromForm(defaults, []);
    const s = validateScenario({
      version: 1,
      dtS: 0.05,
      environment: { current: { setDeg: 90, driftKn: 2 } },
      ships: [own],
    });
    const world = buildWorld(s);
    const track = emptyTrack();
    const req: TrialRequest = { kind: 'turning', rudderDeg: 35 };
    const trial = new LiveTrial(
      world,
      req,
      planFor(world.spec(0), req),
      (rad) => world.setRudderCommand(0, rad),
      track,
    );
    appendSample(track, world, 0);
    while (!trial.observe()) {
      world.step();
      appendSample(track, world, 0);
    }
    const cli = runTurningTrial(toShipSpec(s.ships[0]), {
      rudderDeg: 35,
      dtS: 0.05,
      environment: toWorldEnvironment(s),
    }).metrics;
    expect(trial.metrics()).toEqual(cli);
    const still = runTurningTrial(toShipSpec(s.ships[0]), { rudderDeg: 35, dtS: 0.05 }).metrics;
    // Drifted east (to starboard of a northbound start): the transfer grows by about drift × time to 90°.
    expect((cli.transferM as number) - (still.transferM as number)).toBeGreaterThan(
      0.8 * 1.0289 * (still.timeTo90DegS as number),
    );
  });
});
