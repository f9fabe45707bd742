/**
 * The sentences, read back by the parsers a plotter or boat network uses: Signal K's
 * @signalk/nmea0183-signalk (every sentence type, AIS included) and ais-stream-decoder (AIS),
 * compared with the values of a real World run (examples/encounter-crossing.json with both ships
 * turning, so ROT and rudder are not zero).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Parser } from '@signalk/nmea0183-signalk';
import AisDecoder from 'ais-stream-decoder';
import { buildWorld, loadScenario } from '../../../../src/io/scenario';
import { NmeaScheduler } from '../../../../src/io/nmea/scheduler';
import { cogDegOf, sogKnOf } from '../../../../src/sim/overGround';
import { simMmsi } from '../../../../src/io/nmea/mmsi';
import { DEFAULT_START_UTC_MS } from '../../../../src/io/nmea/utcTime';
import type { ShipSnapshot, WorldSnapshot } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';

interface Emitted {
  readonly world: WorldSnapshot;
  readonly sentences: readonly string[];
}

/** Runs the crossing for 180 s (own ship 20° starboard rudder, crosser 15° port) through the scheduler. */
function run(): Emitted[] {
  const world = buildWorld(loadScenario(readFileSync('examples/encounter-crossing.json', 'utf8')));
  world.setRudderCommand(0, degToRad(20));
  world.setRudderCommand(1, degToRad(-15));
  const scheduler = new NmeaScheduler();
  const out: Emitted[] = [];
  const steps = Math.round(180 / 0.05);
  for (let k = 0; k <= steps; k++) {
    const snap = world.snapshot();
    const sentences = scheduler.update(snap);
    if (sentences.length > 0) out.push({ world: snap, sentences });
    world.step();
  }
  return out;
}

const emitted = run();

type Values = Map<string, unknown>;
/** Signal K delta values by path (the context ignored), for one sentence. */
function signalK(parser: Parser, sentence: string): { context?: string; values: Values } {
  const delta = parser.parse(sentence) as {
    context?: string;
    updates: { values: { path: string; value: unknown }[] }[];
  } | null;
  const values: Values = new Map();
  for (const u of delta?.updates ?? []) {
    for (const v of u.values) {
      // Path '' carries objects (name, mmsi…) in several entries: merge them.
      const before = values.get(v.path);
      values.set(v.path, v.path === '' ? { ...(before as object), ...(v.value as object) } : v.value);
    }
  }
  return { context: delta?.context, values };
}

function decodeAis(sentences: readonly string[]): Record<string, unknown>[] {
  const decoder = new AisDecoder();
  const out: Record<string, unknown>[] = [];
  decoder.on('data', (m: string) => out.push(JSON.parse(m) as Record<string, unknown>));
  decoder.on('error', (e: Error) => {
    throw e;
  });
  for (const s of sentences) decoder.write(s);
  return out;
}

/** |a − b| in degrees, across 0/360. */
const angleDiffDeg = (a: number, b: number): number => Math.abs(((a - b + 540) % 360) - 180);
const cogErrDeg = (v: Values, s: ShipSnapshot): number =>
  angleDiffDeg(((v.get('navigation.courseOverGroundTrue') as number) * 180) / Math.PI, cogDegOf(s));
const own = (w: WorldSnapshot): ShipSnapshot => w.ships[0];
const crosser = (w: WorldSnapshot): ShipSnapshot => w.ships[1];
const POS_TOL_DEG = 1e-6; // 5-decimal minutes: ±1e-5/60 / 2

describe('own-ship sentences through @signalk/nmea0183-signalk', () => {
  const bySecond = emitted.filter((e) => e.sentences.some((s) => s.startsWith('$GPRMC')));

  it('sends the own-ship set once per simulated second', () => {
    expect(bySecond.length).toBe(181);
    bySecond.forEach((e, i) => expect(Math.floor(e.world.tS + 1e-9)).toBe(i));
  });

  it('RMC, GGA, VTG, HDT, ROT and RSA match the simulated ship', () => {
    let turning = 0;
    for (const e of bySecond.filter((_, i) => i % 15 === 5)) {
      const p = new Parser();
      const s = own(e.world);
      const get = (prefix: string) => {
        const line = e.sentences.find((x) => x.startsWith(prefix));
        expect(line, prefix).toBeDefined();
        return signalK(p, line as string).values;
      };
      const rmc = get('$GPRMC');
      const pos = rmc.get('navigation.position') as { latitude: number; longitude: number };
      expect(pos.latitude).toBeCloseTo(s.latDeg, 6);
      expect(Math.abs(pos.longitude - s.lngDeg)).toBeLessThan(POS_TOL_DEG);
      expect(rmc.get('navigation.speedOverGround') as number).toBeCloseTo(knToMps(sogKnOf(s)), 2);
      expect(cogErrDeg(rmc, s)).toBeLessThanOrEqual(0.05 + 1e-9);
      expect(rmc.get('navigation.datetime')).toBe(
        new Date(DEFAULT_START_UTC_MS + Math.round(s.tS * 1000)).toISOString(),
      );
      const gga = get('$GPGGA');
      const gpos = gga.get('navigation.position') as { latitude: number; longitude: number };
      expect(Math.abs(gpos.latitude - s.latDeg)).toBeLessThan(POS_TOL_DEG);
      expect(Math.abs(gpos.longitude - s.lngDeg)).toBeLessThan(POS_TOL_DEG);
      const vtg = get('$GPVTG');
      expect(vtg.get('navigation.speedOverGround') as number).toBeCloseTo(knToMps(sogKnOf(s)), 2);
      expect(cogErrDeg(vtg, s)).toBeLessThanOrEqual(0.05 + 1e-9);
      const hdt = get('$HEHDT').get('navigation.headingTrue') as number;
      expect(angleDiffDeg((hdt * 180) / Math.PI, s.headingDeg)).toBeLessThanOrEqual(0.05 + 1e-9);
      const rot = get('$TIROT').get('navigation.rateOfTurn') as number;
      expect(rot).toBeCloseTo(degToRad(s.rotDegPerS), 4);
      expect(get('$IIRSA').get('steering.rudderAngle') as number).toBeCloseTo(degToRad(s.rudderDeg), 3);
      if (Math.abs(s.rotDegPerS) > 0.05) turning++;
    }
    expect(turning).toBeGreaterThan(5);
  });
});

describe('AIS for the traffic ship', () => {
  const ais = emitted.filter((e) => e.sentences.some((s) => s.startsWith('!AIVDM')));
  const aisOf = (e: Emitted) => e.sentences.filter((s) => s.startsWith('!AIVDM'));

  it('starts with type 5 and reports type 1 at the class A interval (10 s, 3⅓ s turning)', () => {
    const first = decodeAis(aisOf(ais[0]));
    expect(first.map((m) => m.type)).toEqual([5, 1]);
    const times = ais.map((e) => e.world.tS);
    const gaps = times.slice(1).map((t, i) => t - times[i]);
    for (const g of gaps) expect([10, 10 / 3].some((iv) => Math.abs(g - iv) < 0.051)).toBe(true);
    expect(gaps.some((g) => g < 4)).toBe(true);
  });

  it('ais-stream-decoder reads MMSI, position, SOG, COG, heading, name and dimensions', () => {
    const first = decodeAis(aisOf(ais[0]));
    const s = crosser(ais[0].world);
    const t5 = first[0];
    expect(t5.mmsi).toBe(simMmsi(1));
    expect(t5.name).toBe('CROSSER');
    expect(t5.callsign).toBe('MTS0002');
    expect((t5.dimBow as number) + (t5.dimStern as number)).toBe(s.lengthM);
    expect((t5.dimPort as number) + (t5.dimStarboard as number)).toBe(s.breadthM);
    for (const e of ais) {
      const t1 = decodeAis(aisOf(e)).find((m) => m.type === 1);
      expect(t1).toBeDefined();
      const m = t1 as Record<string, number>;
      const c = crosser(e.world);
      expect(m.mmsi).toBe(simMmsi(1));
      expect(m.navStatus).toBe(0);
      expect(Math.abs(m.lat - c.latDeg)).toBeLessThan(1 / 600_000);
      expect(Math.abs(m.lon - c.lngDeg)).toBeLessThan(1 / 600_000);
      expect(Math.abs(m.speedOverGround - sogKnOf(c))).toBeLessThanOrEqual(0.05 + 1e-9);
      expect(angleDiffDeg(m.courseOverGround, cogDegOf(c))).toBeLessThanOrEqual(0.05 + 1e-9);
      expect(angleDiffDeg(m.heading, c.headingDeg)).toBeLessThanOrEqual(0.5);
      expect(m.utcSecond).toBe(Math.floor(c.tS) % 60);
    }
  });

  it('Signal K reads the same target, including the AIS-encoded rate of turn', () => {
    let signedTurns = 0;
    for (const e of ais) {
      const p = new Parser();
      const c = crosser(e.world);
      const values: Values = new Map();
      let context: string | undefined;
      for (const line of aisOf(e)) {
        const r = signalK(p, line);
        context = r.context ?? context;
        r.values.forEach((v, k) =>
          values.set(k, k === '' ? { ...(values.get(k) as object), ...(v as object) } : v),
        );
      }
      expect(context).toBe(`vessels.urn:mrn:imo:mmsi:${simMmsi(1)}`);
      const pos = values.get('navigation.position') as { latitude: number; longitude: number };
      expect(Math.abs(pos.latitude - c.latDeg)).toBeLessThan(1 / 600_000);
      expect(Math.abs(pos.longitude - c.lngDeg)).toBeLessThan(1 / 600_000);
      expect(values.get('navigation.headingTrue') as number).toBeCloseTo(degToRad(c.headingDeg), 1);
      // AIS ROT = 4.733·√(°/min), integer: compare in the encoded domain (±0.5 of a step).
      const rot = values.get('navigation.rateOfTurn') as number | undefined;
      const rotDegPerMin = c.rotDegPerS * 60;
      if (rot === undefined) {
        expect(Math.abs(rotDegPerMin)).toBeLessThan(0.02);
      } else {
        const decodedDegPerMin = ((rot * 180) / Math.PI) * 60;
        const enc = (x: number) => Math.sign(x) * 4.733 * Math.sqrt(Math.abs(x));
        expect(Math.abs(enc(decodedDegPerMin) - enc(rotDegPerMin))).toBeLessThanOrEqual(0.5001);
        if (rotDegPerMin < -6) signedTurns++;
      }
      if (e === ais[0]) {
        const design = values.get('design.length') as { overall: number } | undefined;
        expect(design?.overall).toBe(c.lengthM);
        expect(values.get('design.beam')).toBe(c.breadthM);
        expect(values.get('')).toMatchObject({ name: 'CROSSER' });
      }
    }
    expect(signedTurns).toBeGreaterThan(3);
  });
});

describe('with a current', () => {
  it('RMC and AIS report speed and course over ground, not through the water', () => {
    const scenario = JSON.parse(readFileSync('examples/encounter-crossing.json', 'utf8')) as {
      environment?: unknown;
    };
    scenario.environment = { current: { setDeg: 90, driftKn: 2 } };
    const world = buildWorld(loadScenario(JSON.stringify(scenario)));
    world.steps(Math.round(30 / 0.05));
    const snap = world.snapshot();
    const s = own(snap);
    expect(Math.abs(sogKnOf(s) - s.speedKn)).toBeGreaterThan(0.05);
    const lines = new NmeaScheduler().update(snap);
    const rmc = signalK(new Parser(), lines.find((l) => l.startsWith('$GPRMC')) as string).values;
    expect(rmc.get('navigation.speedOverGround') as number).toBeCloseTo(knToMps(sogKnOf(s)), 2);
    expect(cogErrDeg(rmc, s)).toBeLessThanOrEqual(0.05 + 1e-9);
    const t1 = decodeAis(lines.filter((l) => l.startsWith('!AIVDM'))).find((m) => m.type === 1);
    expect(Math.abs((t1?.speedOverGround as number) - sogKnOf(crosser(snap)))).toBeLessThanOrEqual(
      0.05 + 1e-9,
    );
  });
});
