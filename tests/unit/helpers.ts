import { afterEach, beforeEach } from 'vitest';
import { ScenarioError, validateScenario } from '../../src/io/scenario';
import { NomotoModel } from '../../src/sim/models/nomoto';
import type { ShipSnapshot, ShipSpec } from '../../src/sim/ship';
import { degToRad, knToMps } from '../../src/units/units';

/** The seed paper's VLCC: K′ 1.4, T′ 2.9, L 320 m, B 58 m, 15.5 kn, rudder 1.76 °/s. */
export function vlccSpec(
  over: Partial<{
    latDeg: number;
    lngDeg: number;
    headingDeg: number;
    rateDegPerS: number;
    commands: { atS: number; deg: number }[];
  }> = {},
): ShipSpec {
  return {
    name: 'VLCC',
    model: new NomotoModel({ kPrime: 1.4, tPrime: 2.9, lengthM: 320, speedMps: knToMps(15.5) }),
    lengthM: 320,
    breadthM: 58,
    start: {
      latRad: degToRad(over.latDeg ?? 22.2),
      lngRad: degToRad(over.lngDeg ?? 91.8),
      headingRad: degToRad(over.headingDeg ?? 0),
    },
    rudder: { rateRadPerS: degToRad(over.rateDegPerS ?? 1.76), maxRad: degToRad(35) },
    rudderCommands: (over.commands ?? [{ atS: 0, deg: 35 }]).map((c) => ({
      atS: c.atS,
      rad: degToRad(c.deg),
    })),
  };
}

/** One ship's snapshot as the charts see it (a VLCC at the origin), for the chart and chart-CSV tests. */
export function chartShip(tS: number, headingDeg: number, rotDegPerS = 0, rudderDeg = 0): ShipSnapshot {
  return {
    index: 0,
    name: 'VLCC',
    modelType: 'nomoto',
    tS,
    latDeg: 0,
    lngDeg: 0,
    northM: 0,
    eastM: 0,
    headingDeg,
    courseDeg: headingDeg,
    rotDegPerS,
    rudderDeg,
    rudderCommandDeg: rudderDeg,
    speedKn: 15.5,
    driftDeg: 0,
    distanceRunM: 0,
    lengthM: 320,
    breadthM: 58,
  };
}

/** The issues `validateScenario` reports for `data` (none: []); any other throw escapes. */
export function scenarioIssues(data: unknown): string[] {
  try {
    validateScenario(data);
  } catch (e) {
    if (e instanceof ScenarioError) return [...e.issues];
    throw e;
  }
  return [];
}

/**
 * Replaces requestAnimationFrame for each test of the file with a hand-driven one: the callback of
 * the last request waits until the test calls the returned `frame(ms)` (one browser frame).
 */
export function manualAnimationFrames(): { frame: (ms: number) => void; pending: () => boolean } {
  let pending: ((t: number) => void) | null = null;
  const g = globalThis as unknown as { requestAnimationFrame: unknown; cancelAnimationFrame: unknown };
  beforeEach(() => {
    g.requestAnimationFrame = (cb: (t: number) => void) => {
      pending = cb;
      return 1;
    };
    g.cancelAnimationFrame = () => (pending = null);
  });
  afterEach(() => {
    delete g.requestAnimationFrame;
    delete g.cancelAnimationFrame;
    pending = null;
  });
  return { frame: (ms) => pending!(ms), pending: () => pending !== null };
}

/**
 * A localStorage stand-in (Node has none), in memory; a value longer than `limitChars` is refused
 * as a full store refuses it (QuotaExceededError).
 */
export function memoryStorage(limitChars = Infinity): Storage {
  const m = new Map<string, string>();
  return {
    get length() {
      return m.size;
    },
    clear: () => m.clear(),
    getItem: (k) => m.get(k) ?? null,
    key: (i) => [...m.keys()][i] ?? null,
    removeItem: (k) => void m.delete(k),
    setItem: (k, v) => {
      const text = String(v);
      if (text.length > limitChars) throw new Error('QuotaExceededError');
      m.set(k, text);
    },
  };
}
