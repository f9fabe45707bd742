/**
 * The avoidance system in the world's step (sim/world/systems/avoidance.ts): closed forms and
 * properties of whole encounters run through World.step — a head-on pair passes port to port; the
 * stand-on ship holds course and speed while the give-way ship acts; the stand-on ship left to act
 * alone never alters to port; a ship steered by hand never avoids but is avoided; a route ship
 * re-joins her line; the same encounter turned to any heading or moved anywhere gives the same
 * manoeuvre; replay is bit-identical, and so is a run restored from a checkpoint mid-manoeuvre.
 */
import { describe, expect, it } from 'vitest';
import { MODE_MANOEUVRING } from '../../../../src/sim/avoidance/avoidanceState';
import { DEFAULT_AVOIDANCE } from '../../../../src/sim/avoidance/settings';
import { encodePackedCheckpoint, packCheckpoint, restoreCheckpoint } from '../../../../src/sim/packed/index';
import { distanceRad } from '../../../../src/geo/spherical';
import { wrapRadPi } from '../../../../src/units/units';
import { buildWorld, validateScenario } from '../../../../src/io/scenario';
import { trafficFleetFile } from '../../../scenarioFiles';
import { encounterWorld, firstAlteration, run, type TestShip } from './avoidanceFixtures';

const HEAD_ON: TestShip[] = [
  { n: 0, e: -11_000, headingDeg: 90 },
  { n: 200, e: 11_000, headingDeg: 270 },
];
/** The other ship comes from her starboard side: S0 gives way, S1 stands on. */
const CROSSING: TestShip[] = [
  { n: -10_000, e: 0, headingDeg: 0, route: true },
  { n: 0, e: 10_000, headingDeg: 270 },
];

describe('avoidance in the world step', () => {
  it('a head-on pair both alter to starboard and pass port to port, clear, then resume', () => {
    const w = encounterWorld(HEAD_ON);
    let best = Infinity;
    let sideAtCpa = 0;
    for (let k = 0; k < 30_000; k++) {
      w.step();
      const d = distanceRad(w.latRad(0), w.lngRad(0), w.latRad(1), w.lngRad(1));
      if (d < best) {
        best = d;
        const bearing = Math.atan2(
          (w.lngRad(1) - w.lngRad(0)) * Math.cos(w.latRad(0)),
          w.latRad(1) - w.latRad(0),
        );
        sideAtCpa = Math.sign(wrapRadPi(bearing - w.state(0)[2]));
      }
    }
    expect(sideAtCpa).toBe(-1); // the other on her port side: port to port
    expect(best).toBeGreaterThan(0.9 * DEFAULT_AVOIDANCE.safeCpaM);
    const kinds = w.avoidanceLog().map((e) => `${e.kind} ${e.ship}→${e.other}`);
    expect(kinds).toEqual(['avoid_head_on 0→1', 'avoid_head_on 1→0', 'resume 0→1', 'resume 1→0']);
  });

  it('the head-on pair first alters to starboard', () => {
    const t = run(encounterWorld(HEAD_ON), 1500);
    for (const a of t.alteration) expect(firstAlteration(a)?.deg).toBeGreaterThan(5);
  });

  it('in a crossing the stand-on ship holds course and speed while the give-way ship acts, and the give-way ship re-joins her route', () => {
    const w = encounterWorld(CROSSING);
    const t = run(w, 3000);
    expect(Math.max(...t.alteration[1].map(Math.abs))).toBeLessThan(0.05);
    expect(w.engineOrder(1)).toBe('full_ahead');
    expect(w.engineHistory(1)).toEqual([]);
    expect(firstAlteration(t.alteration[0])?.deg).toBeGreaterThan(5);
    expect(t.minSepM).toBeGreaterThan(0.9 * DEFAULT_AVOIDANCE.safeCpaM);
    expect(t.offLineM[0]).toBeLessThan(10); // back on her line
    expect(w.avoidanceLog().map((e) => `${e.kind} ${e.ship}`)).toEqual(['avoid_crossing 0', 'resume 0']);
  });

  it('a stand-on ship whose give-way ship does nothing acts alone at standOnActS, never to port', () => {
    const blind: TestShip[] = [{ ...CROSSING[0], avoid: 'none' }, CROSSING[1]];
    const w = encounterWorld(blind);
    const t = run(w, 3000);
    const acted = w.avoidanceLog().find((e) => e.kind === 'avoid_stand_on');
    expect(acted?.ship).toBe(1);
    expect(acted?.tcpaS).toBeLessThanOrEqual(DEFAULT_AVOIDANCE.standOnActS);
    // never to port (the give-way ship is on her port side)
    expect(Math.min(...t.alteration[1])).toBeGreaterThan(-0.05);
    expect(Math.max(...t.alteration[1])).toBeGreaterThan(5);
    expect(Math.max(...t.alteration[0].map(Math.abs))).toBeLessThan(0.05);
  });

  it('a ship steered by hand never avoids, but the others keep clear of her', () => {
    const w = encounterWorld([{ ...HEAD_ON[0], avoid: 'hand' }, HEAD_ON[1]]);
    w.setAvoidance(0, DEFAULT_AVOIDANCE); // on, but no pilot to steer her
    const t = run(w, 2500);
    expect(Math.max(...t.alteration[0].map(Math.abs))).toBe(0);
    expect(w.avoidanceLog().every((e) => e.ship === 1)).toBe(true);
    expect(firstAlteration(t.alteration[1])?.deg).toBeGreaterThan(5);
    expect(t.minSepM).toBeGreaterThan(0.9 * DEFAULT_AVOIDANCE.safeCpaM);
  });

  it('the same encounter turned to another heading and moved across the globe gives the same manoeuvre', () => {
    const wa = encounterWorld(CROSSING);
    const a = run(wa, 2000);
    const decisions = (w: typeof wa) => w.avoidanceLog().map((e) => `${e.tS} ${e.kind} ${e.ship}`);
    for (const [lat, lng, turn] of [
      [50, 180, 45], // meeting on the antimeridian: one ship on either side of it
      [60, -3, 137],
      [-33, 18, 250],
    ]) {
      const wb = encounterWorld(CROSSING, lat, lng, turn);
      const b = run(wb, 2000);
      expect(decisions(wb)).toEqual(decisions(wa));
      // the same course alteration to a tenth of a degree or so (the route is a great circle, the sphere's
      // curvature differs from place to place)
      for (let i = 0; i < 2; i++)
        a.alteration[i].forEach((x, k) => expect(Math.abs(b.alteration[i][k] - x)).toBeLessThan(0.25));
    }
  });

  it('replays bit for bit, and a run restored from a checkpoint mid-manoeuvre goes on to the same bits', () => {
    const a = encounterWorld(CROSSING);
    const b = encounterWorld(CROSSING);
    a.steps(9000); // 900 s: S0 is manoeuvring
    expect(a.avoidanceState().mode[0]).toBe(MODE_MANOEUVRING);
    const cp = packCheckpoint(a);
    expect(cp.avoidance).toBeDefined();
    const c = encounterWorld(CROSSING);
    c.setAvoidance(0, null); // the checkpoint gives it back
    restoreCheckpoint(c, cp);
    expect(c.avoidance(0)).toEqual(DEFAULT_AVOIDANCE);
    a.steps(12_000);
    b.steps(21_000);
    c.steps(12_000);
    const bits = (w: typeof a) => encodePackedCheckpoint(packCheckpoint(w));
    expect(bits(b)).toBe(bits(a));
    expect(bits(c)).toBe(bits(a));
    expect(c.avoidanceLog().map((e) => e.kind)).toEqual(['resume']);
  });

  it('a checkpoint of a world without avoidance holds none, and restores to none', () => {
    const w = encounterWorld(CROSSING.map((s) => ({ ...s, avoid: 'none' as const })));
    w.steps(100);
    const cp = packCheckpoint(w);
    expect(cp.avoidance).toBeUndefined();
    const v = encounterWorld(CROSSING);
    restoreCheckpoint(v, cp);
    expect(v.avoidance(0)).toBeNull();
    expect(v.avoidance(1)).toBeNull();
  });
});

describe('avoidance in a checkpoint of a fleet', () => {
  it('200 generated ships keeping a lookout: restored mid-run, they go on to the same bits', () => {
    const s = validateScenario(trafficFleetFile(200, {}, { rules: 'colreg' }));
    const a = buildWorld(s);
    a.steps(2400); // 120 s: lookouts at 120 checks
    const cp = packCheckpoint(a);
    expect(a.avoidanceLog().length).toBeGreaterThan(0);
    const b = buildWorld(s);
    restoreCheckpoint(b, structuredClone(cp));
    const bits = (w: typeof a) => encodePackedCheckpoint(packCheckpoint(w));
    expect(bits(b)).toBe(bits(a));
    a.steps(1200);
    b.steps(1200);
    expect(bits(b)).toBe(bits(a));
  });
});
