/**
 * Nomoto K′/T′ fitted to the own ship's recorded run (pure: no DOM). Calls sim/identify.ts
 * (`identifyKT`, the CLI's --identify) on the record (t, ψ, r, δ every step), with the approach
 * speed (the first sample's) as U for K′ = K·L/U and T′ = T·U/L, and builds the overlay: the
 * fitted K-T response (simulateKt, driven by the recorded rudder) as heading vs time and as a
 * track, the latter dead-reckoned with the recorded speed along the fitted heading (a K-T model
 * has no drift).
 */
import { identifyKT, type KtFit } from '../../sim/models/identify';
import type { Track } from '../../sim/trials/index';
import { radToDeg } from '../../units/units';

export interface KtOverlay {
  readonly tS: Float64Array;
  readonly recordedHeadingDeg: Float64Array;
  readonly fittedHeadingDeg: Float64Array;
  readonly recordedNorthM: Float64Array;
  readonly recordedEastM: Float64Array;
  readonly fittedNorthM: Float64Array;
  readonly fittedEastM: Float64Array;
}

export interface KtFitOutcome {
  readonly fit: Omit<KtFit, 'fitted'>;
  /** U used for K′ and T′, m/s. */
  readonly speedMps: number;
  readonly lengthM: number;
  readonly durationS: number;
  /** Largest distance between the recorded and the fitted track, m. */
  readonly maxTrackErrorM: number;
  /** At most `maxPoints` points, evenly picked, for drawing. */
  readonly overlay: KtOverlay;
}

export function fitRecord(track: Track, lengthM: number, maxPoints = 400): KtFitOutcome {
  const n = track.tS.length;
  if (n < 10) throw new RangeError('Run the ship a little first: the fit needs at least 10 samples.');
  const speedMps = track.speedMps[0];
  const full = identifyKT({
    tS: track.tS,
    rudderRad: track.rudderRad ?? [],
    headingRad: track.headingRad,
    rotRadPerS: track.rotRadPerS,
    lengthM,
    speedMps,
  });
  const { fitted, ...fit } = full;
  // Dead-reckon the fitted track with the recorded speed (trapezoid per sample).
  const fn = new Float64Array(n);
  const fe = new Float64Array(n);
  fn[0] = track.northM[0];
  fe[0] = track.eastM[0];
  let maxErr = 0;
  for (let i = 1; i < n; i++) {
    const h = track.tS[i] - track.tS[i - 1];
    const a = fitted.headingRad[i - 1];
    const b = fitted.headingRad[i];
    const ua = track.speedMps[i - 1];
    const ub = track.speedMps[i];
    fn[i] = fn[i - 1] + 0.5 * h * (ua * Math.cos(a) + ub * Math.cos(b));
    fe[i] = fe[i - 1] + 0.5 * h * (ua * Math.sin(a) + ub * Math.sin(b));
    maxErr = Math.max(maxErr, Math.hypot(fn[i] - track.northM[i], fe[i] - track.eastM[i]));
  }
  const m = Math.min(n, Math.max(2, maxPoints));
  const pick = (k: number) => Math.round((k * (n - 1)) / (m - 1));
  const col = (f: (i: number) => number) => Float64Array.from({ length: m }, (_, k) => f(pick(k)));
  const overlay: KtOverlay = {
    tS: col((i) => track.tS[i]),
    recordedHeadingDeg: col((i) => radToDeg(track.headingRad[i])),
    fittedHeadingDeg: col((i) => radToDeg(fitted.headingRad[i])),
    recordedNorthM: col((i) => track.northM[i]),
    recordedEastM: col((i) => track.eastM[i]),
    fittedNorthM: col((i) => fn[i]),
    fittedEastM: col((i) => fe[i]),
  };
  return {
    fit,
    speedMps,
    lengthM,
    durationS: track.tS[n - 1] - track.tS[0],
    maxTrackErrorM: maxErr,
    overlay,
  };
}
