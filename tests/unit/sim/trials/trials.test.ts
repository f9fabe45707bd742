import { describe, expect, it } from 'vitest';
import {
  ZigzagHelmsman,
  TurningHelmsman,
  emptyTrack,
  firstOvershootLimit1010Deg,
  fitCircle,
  runTurningTrial,
  runZigzagTrial,
  secondOvershootLimit1010Deg,
  turningMetrics,
  unwrapHeadings,
  zigzagMetrics,
  type MutableTrack,
} from '../../../../src/sim/trials/index';
import { NomotoModel, nomotoIndices } from '../../../../src/sim/models/nomoto';
import type { ShipSpec } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';

const RAD = Math.PI / 180;

/** A ship on a circle of radius R at speed V from heading psi0, side +1 starboard / −1 port. */
function circleTrack(
  R: number,
  V: number,
  psi0: number,
  side: 1 | -1,
  durationS: number,
  h: number,
): MutableTrack {
  const tr = emptyTrack();
  const cN = R * Math.cos(psi0 + side * (Math.PI / 2));
  const cE = R * Math.sin(psi0 + side * (Math.PI / 2));
  for (let k = 0; k * h <= durationS + 1e-9; k++) {
    const t = k * h;
    const th = (V * t) / R;
    const a = psi0 - side * (Math.PI / 2) + side * th;
    tr.tS.push(t);
    tr.northM.push(cN + R * Math.cos(a));
    tr.eastM.push(cE + R * Math.sin(a));
    // Wrapped to [0, 2π) as a recorder would give it: the metrics must unwrap.
    tr.headingRad.push((((psi0 + side * th) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI));
    tr.speedMps.push(V);
  }
  return tr;
}

const U = knToMps(15.5);
const L = 320;
const { kPerS: K, tS: T } = nomotoIndices({ kPrime: 1.4, tPrime: 2.9, lengthM: L, speedMps: U });

/** Closed-form K-T step response from rest: ψ(t) = Kδ(t − T(1 − e^(−t/T))). */
const ktPsi = (kd: number, t: number) => kd * (t - T * (1 - Math.exp(-t / T)));

/** Positions along the K-T step response by 3-point Gauss–Legendre per sample interval (≈ exact). */
function ktTurnTrack(kd: number, durationS: number, h: number): MutableTrack {
  const tr = emptyTrack();
  const g = [(1 - Math.sqrt(3 / 5)) / 2, 0.5, (1 + Math.sqrt(3 / 5)) / 2];
  const w = [5 / 18, 8 / 18, 5 / 18];
  let n = 0;
  let e = 0;
  for (let k = 0; k * h <= durationS + 1e-9; k++) {
    const t = k * h;
    if (k > 0) {
      for (let j = 0; j < 3; j++) {
        const tau = t - h + g[j] * h;
        const p = ktPsi(kd, tau);
        n += w[j] * h * U * Math.cos(p);
        e += w[j] * h * U * Math.sin(p);
      }
    }
    tr.tS.push(t);
    tr.northM.push(n);
    tr.eastM.push(e);
    tr.headingRad.push(ktPsi(kd, t));
    tr.speedMps.push(U);
  }
  return tr;
}

/** Time at which ψ(t) = target for the K-T step response (bisection to machine precision). */
function ktTimeAt(kd: number, target: number): number {
  let lo = 0;
  let hi = 1e5;
  for (let i = 0; i < 200; i++) {
    const mid = (lo + hi) / 2;
    if (ktPsi(kd, mid) < target) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

/** ∫0^t1 U cos ψ, U sin ψ by composite Simpson with many intervals (reference values). */
function ktPos(kd: number, t1: number): [number, number] {
  const m = 200000;
  const h = t1 / m;
  let sn = 0;
  let se = 0;
  for (let i = 0; i <= m; i++) {
    const c = i === 0 || i === m ? 1 : i % 2 ? 4 : 2;
    const p = ktPsi(kd, i * h);
    sn += c * Math.cos(p);
    se += c * Math.sin(p);
  }
  return [(U * h * sn) / 3, (U * h * se) / 3];
}

describe('turning metrics on analytic tracks', () => {
  it('a circle gives advance = transfer = R, tactical = steady diameter = 2R, exact times, no speed loss', () => {
    const R = 480;
    const V = 4;
    for (const side of [1, -1] as const) {
      const tr = circleTrack(R, V, degToRad(30), side, (4 * Math.PI * R) / V, 0.5);
      const m = turningMetrics(tr, { lengthM: L });
      expect(m.side).toBe(side > 0 ? 'starboard' : 'port');
      expect(m.advanceM as number).toBeCloseTo(R, 2);
      expect(m.transferM as number).toBeCloseTo(R, 2);
      expect(m.tacticalDiameterM as number).toBeCloseTo(2 * R, 2);
      expect(m.steadyTurningDiameterM as number).toBeCloseTo(2 * R, 6);
      expect(m.timeTo90DegS as number).toBeCloseTo((Math.PI / 2) * (R / V), 6);
      expect(m.timeTo180DegS as number).toBeCloseTo(Math.PI * (R / V), 6);
      expect(m.speedLossPct as number).toBeCloseTo(0, 12);
      expect(m.steadyRotDegPerS as number).toBeCloseTo(V / R / RAD, 6);
      expect(m.imo.every((c) => c.pass)).toBe(true);
      expect(m.imo[0].limit).toBe(4.5 * L);
      expect(m.imo[1].limit).toBe(5 * L);
    }
  });

  it('fails the IMO limits for a circle too wide (R = 3 L: tactical diameter 6 L > 5 L)', () => {
    const R = 3 * L;
    const tr = circleTrack(R, 5, 0, 1, (Math.PI * R) / 5 + 10, 0.5);
    const m = turningMetrics(tr, { lengthM: L });
    expect(m.imo[0].pass).toBe(true); // advance 3 L ≤ 4.5 L
    expect(m.imo[1].pass).toBe(false); // tactical diameter 6 L > 5 L
    expect(m.steadyTurningDiameterM).toBeNull(); // never reached 360°
  });

  it('the K-T closed form gives its exact advance, transfer, tactical diameter and times', () => {
    const kd = K * degToRad(35);
    const tr = ktTurnTrack(kd, 2000, 0.1);
    const m = turningMetrics(tr, { lengthM: L, steadyFromDeg: 1080 });
    const t90 = ktTimeAt(kd, Math.PI / 2);
    const t180 = ktTimeAt(kd, Math.PI);
    const [adv, tra] = ktPos(kd, t90);
    const [, td] = ktPos(kd, t180);
    expect(m.timeTo90DegS as number).toBeCloseTo(t90, 4);
    expect(m.timeTo180DegS as number).toBeCloseTo(t180, 4);
    expect(m.advanceM as number).toBeCloseTo(adv, 3);
    expect(m.transferM as number).toBeCloseTo(tra, 3);
    expect(m.tacticalDiameterM as number).toBeCloseTo(td, 3);
    // Steady circle of the K-T model: diameter 2U/(Kδ) (transient e^(−t/T) < 1e-5 after 1080°).
    expect(Math.abs((m.steadyTurningDiameterM as number) / ((2 * U) / kd) - 1)).toBeLessThan(1e-4);
  });

  it('the trial runner on a Nomoto ship with an instantaneous rudder reproduces the closed form', () => {
    const spec: ShipSpec = {
      name: 'VLCC',
      model: new NomotoModel({ kPrime: 1.4, tPrime: 2.9, lengthM: L, speedMps: U }),
      lengthM: L,
      breadthM: 58,
      start: { latRad: degToRad(22), lngRad: degToRad(91), headingRad: degToRad(45) },
      rudder: { rateRadPerS: Infinity, maxRad: degToRad(35) },
    };
    const kd = K * degToRad(35);
    const r = runTurningTrial(spec, { rudderDeg: -35, dtS: 0.1, untilHeadingChangeDeg: 400 });
    const [adv, tra] = ktPos(kd, ktTimeAt(kd, Math.PI / 2));
    expect(r.metrics.side).toBe('port');
    expect(r.metrics.advanceM as number).toBeCloseTo(adv, 2);
    expect(r.metrics.transferM as number).toBeCloseTo(tra, 2);
    expect(r.metrics.timeTo90DegS as number).toBeCloseTo(ktTimeAt(kd, Math.PI / 2), 3);
    expect(r.commands).toEqual([{ atS: 0, rad: -degToRad(35) }]);
  });

  it('fits a circle exactly and unwraps headings', () => {
    const x = [1, 0, -1, 0].map((v) => 5 + 2 * v);
    const y = [0, 1, 0, -1].map((v) => -3 + 2 * v);
    const c = fitCircle(x, y) as { cx: number; cy: number; radius: number };
    expect(c.cx).toBeCloseTo(5, 12);
    expect(c.cy).toBeCloseTo(-3, 12);
    expect(c.radius).toBeCloseTo(2, 12);
    expect(fitCircle([0, 1, 2], [0, 1, 2])).toBeNull();
    expect(Array.from(unwrapHeadings([6.2, 0.1, 0.3]))).toEqual([
      6.2,
      6.2 + (0.1 - 6.2 + 2 * Math.PI),
      expect.any(Number),
    ]);
  });
});

/** Exact K-T zig-zag with an instantaneous rudder: switch times, extremes (closed forms). */
function ktZigzagExact(delta: number, psiS: number, nSwitch: number) {
  const segs: { t0: number; psi0: number; r0: number; kd: number }[] = [
    { t0: 0, psi0: 0, r0: 0, kd: K * delta },
  ];
  const at = (s: (typeof segs)[number], tau: number) => ({
    psi: s.psi0 + s.kd * tau + T * (s.r0 - s.kd) * (1 - Math.exp(-tau / T)),
    r: s.kd + (s.r0 - s.kd) * Math.exp(-tau / T),
  });
  const switches: number[] = [];
  const extremes: number[] = [];
  for (let k = 0; k < nSwitch; k++) {
    const s = segs[segs.length - 1];
    const sign = Math.sign(s.kd);
    const target = sign * psiS;
    // Extreme (r = 0) inside this segment, if r starts against the rudder.
    if (s.r0 * sign < 0) {
      const tau = -T * Math.log(s.kd / (s.kd - s.r0));
      extremes.push(at(s, tau).psi);
    }
    let lo = 0;
    let hi = 1e4;
    for (let i = 0; i < 200; i++) {
      const mid = (lo + hi) / 2;
      if (
        sign * (at(s, mid).psi - target) < 0 ||
        (s.r0 * sign < 0 && mid < -T * Math.log(s.kd / (s.kd - s.r0)))
      )
        lo = mid;
      else hi = mid;
    }
    const tau = (lo + hi) / 2;
    const e = at(s, tau);
    switches.push(s.t0 + tau);
    segs.push({ t0: s.t0 + tau, psi0: e.psi, r0: e.r, kd: -s.kd });
  }
  const sample = (t: number) => {
    let s = segs[0];
    for (const q of segs) if (q.t0 <= t) s = q;
    return at(s, t - s.t0).psi;
  };
  return { switches, extremes, sample };
}

describe('zig-zag metrics on the K-T closed form', () => {
  for (const [dDeg, sDeg] of [
    [10, 10],
    [20, 20],
    [15, 5],
  ] as const) {
    it(`${dDeg}°/${sDeg}°: switch times, overshoots and period are the exact ones`, () => {
      const ex = ktZigzagExact(degToRad(dDeg), degToRad(sDeg), 4);
      const h = 0.05;
      const tr = emptyTrack();
      for (let k = 0; k * h <= ex.switches[3] + 5; k++) {
        tr.tS.push(k * h);
        tr.northM.push(0);
        tr.eastM.push(U * k * h);
        tr.headingRad.push(ex.sample(k * h));
        tr.speedMps.push(U);
      }
      const m = zigzagMetrics(tr, { lengthM: L, rudderDeg: dDeg, switchDeg: sDeg });
      expect(m.timeToFirstSwitchS as number).toBeCloseTo(ex.switches[0], 3);
      expect(m.firstOvershootDeg as number).toBeCloseTo(ex.extremes[0] / RAD - sDeg, 4);
      expect(m.secondOvershootDeg as number).toBeCloseTo(-ex.extremes[1] / RAD - sDeg, 4);
      expect(m.periodS as number).toBeCloseTo(ex.switches[2] - ex.switches[0], 3);
      // First overshoot also equals T·r1 − KδT·ln(1 + r1/(Kδ)) with r1 the rate at the 2nd execute.
      const kd = K * degToRad(dDeg);
      const r1 = kd * (1 - Math.exp(-ex.switches[0] / T));
      expect(m.firstOvershootDeg as number).toBeCloseTo((T * r1 - kd * T * Math.log(1 + r1 / kd)) / RAD, 4);
      if (dDeg === 10 && sDeg === 10) {
        expect(m.imo.map((c) => c.criterion.slice(0, 20))).toHaveLength(3);
        expect(m.imo[1].limit).toBe(firstOvershootLimit1010Deg(L / U));
      } else if (dDeg === 20) expect(m.imo).toHaveLength(1);
      else expect(m.imo).toHaveLength(0);
    });
  }

  it('the zig-zag runner on a Nomoto ship with an instantaneous rudder matches the closed form', () => {
    const spec: ShipSpec = {
      name: 'VLCC',
      model: new NomotoModel({ kPrime: 1.4, tPrime: 2.9, lengthM: L, speedMps: U }),
      lengthM: L,
      breadthM: 58,
      start: { latRad: 0.1, lngRad: 0.2, headingRad: degToRad(350) },
      rudder: { rateRadPerS: Infinity, maxRad: degToRad(35) },
    };
    const ex = ktZigzagExact(degToRad(10), degToRad(10), 4);
    const r = runZigzagTrial(spec, { rudderDeg: 10, switchDeg: 10, dtS: 0.02 });
    // The helmsman acts at step boundaries: switch times within one step.
    expect(Math.abs((r.metrics.timeToFirstSwitchS as number) - ex.switches[0])).toBeLessThan(0.03);
    expect(Math.abs((r.metrics.firstOvershootDeg as number) - (ex.extremes[0] / RAD - 10))).toBeLessThan(
      0.01,
    );
    expect(Math.abs((r.metrics.secondOvershootDeg as number) - (-ex.extremes[1] / RAD - 10))).toBeLessThan(
      0.01,
    );
    expect(r.commands.length).toBe(6);
    expect(r.commands[1].rad).toBe(-degToRad(10));
  });
});

describe('helmsmen and IMO limits', () => {
  it('turning helmsman executes once; zig-zag reverses at ±ψs around the execute heading', () => {
    const t = new TurningHelmsman(0.5, 10);
    expect(t.update(5)).toBeNull();
    expect(t.update(10)).toBe(0.5);
    expect(t.update(11)).toBeNull();
    const z = new ZigzagHelmsman(0.2, 0.1, -1);
    expect(z.update(0, 1)).toBe(-0.2);
    expect(z.update(1, 0.95)).toBeNull();
    expect(z.update(2, 0.89)).toBe(0.2); // heading changed 0.11 to port
    expect(z.update(3, 1.05)).toBeNull();
    expect(z.update(4, 1.1)).toBe(-0.2);
    expect(z.executes).toBe(3);
  });

  it('MSC.137(76) overshoot limits as functions of L/V', () => {
    expect(firstOvershootLimit1010Deg(5)).toBe(10);
    expect(firstOvershootLimit1010Deg(20)).toBe(15);
    expect(firstOvershootLimit1010Deg(30)).toBe(20);
    expect(firstOvershootLimit1010Deg(45)).toBe(20);
    expect(secondOvershootLimit1010Deg(9.9)).toBe(25);
    expect(secondOvershootLimit1010Deg(20)).toBe(32.5);
    expect(secondOvershootLimit1010Deg(30)).toBe(40);
  });
});
