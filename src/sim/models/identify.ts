/**
 * Nomoto K-T identification from a recorded run (t, ψ and/or r, δ) by least squares.
 *
 * Model: T·ṙ + r = K·(δ − δ0), ψ̇ = r; K′ = K·L/U, T′ = T·U/L (DESIGN.md). δ0 is the neutral
 * rudder offset (fitted too; a single-screw ship's response is not symmetric about δ = 0).
 *
 * 1. Linear estimate from the integrated equation (no differentiation of noisy data):
 *    with the rate of turn:  r(t) − r(0) = (K/T)·∫δ − (1/T)·∫r − (Kδ0/T)·t       → (K/T, 1/T, Kδ0/T);
 *    with heading only:      T·(ψ − ψ0) − (T·r0)·t − K·∬δ + Kδ0·t²/2 = −∫(ψ − ψ0) → (T, T·r0, K, Kδ0).
 *    Integrals are cumulative trapezoids over the samples.
 * 2. Gauss–Newton (Levenberg–Marquardt) refinement of (K, T, r0, δ0) on the simulated response: the K-T model driven by
 *    the recorded δ (exact discretisation for δ linear between samples) is fitted to the recorded
 *    heading (or rate of turn if no heading is given), minimising the sum of squared errors.
 * The fit error is reported as the RMS and maximum difference between the recorded and the fitted
 * response. Radians, seconds and metres inside; degree fields are named so.
 */
import { unwrapHeadings } from '../trials/track';
import { degToRad, radToDeg } from '../../units/units';

export interface IdentifyInput {
  /** Sample times, s (increasing, at least 10 samples). */
  readonly tS: ArrayLike<number>;
  /** Rudder angle, rad, at each sample (positive = starboard). */
  readonly rudderRad: ArrayLike<number>;
  /** Heading, rad (unwrapped or not). Give this and/or `rotRadPerS`. */
  readonly headingRad?: ArrayLike<number>;
  /** Rate of turn, rad/s. */
  readonly rotRadPerS?: ArrayLike<number>;
  /** Ship length L, m. */
  readonly lengthM: number;
  /** Reference speed U for K′ and T′, m/s (the approach speed). */
  readonly speedMps: number;
  /**
   * Fit the neutral-rudder offset δ0 too. Default: only when the rudder went both ways (beyond
   * ±0.5°). With the rudder on one side only (a turning circle), K and K·δ0 are almost collinear and
   * a joint fit is meaningless, so δ0 is then held at 0 and a warning says so.
   */
  readonly fitBias?: boolean;
}

export interface KtFit {
  readonly kPerS: number;
  readonly tS: number;
  readonly kPrime: number;
  readonly tPrime: number;
  /** Initial rate of turn of the fitted response, rad/s. */
  readonly r0RadPerS: number;
  /**
   * Neutral-rudder offset δ0 of the fitted model T·ṙ + r = K·(δ − δ0), degrees: the rudder angle
   * that keeps a straight course (≈ 0 for a symmetric ship; a single screw makes it non-zero).
   */
  readonly rudderBiasDeg: number;
  /** Whether δ0 was fitted (false: held at 0, see IdentifyInput.fitBias). */
  readonly biasFitted: boolean;
  /** Why the numbers deserve caution, in words (empty when none). */
  readonly warnings: readonly string[];
  /** Which record the refinement fitted. */
  readonly fittedTo: 'heading' | 'rateOfTurn';
  /**
   * Linear (integrated-equation) estimate before refinement; T ≤ 0 or NaN there means the record
   * has no stable first-order linear fit (e.g. a course-unstable ship) and the refinement started
   * from a grid of T′ instead. The refined T is always > 0: the best stable K-T model.
   */
  readonly linear: { readonly kPerS: number; readonly tS: number };
  readonly rmsHeadingErrorDeg: number | null;
  readonly maxHeadingErrorDeg: number | null;
  readonly rmsRotErrorDegPerS: number | null;
  readonly samples: number;
  /** The fitted K-T response at the sample times (for an overlay). */
  readonly fitted: { readonly headingRad: Float64Array; readonly rotRadPerS: Float64Array };
}

function cumTrapz(t: ArrayLike<number>, x: ArrayLike<number>): Float64Array {
  const out = new Float64Array(t.length);
  for (let i = 1; i < t.length; i++) out[i] = out[i - 1] + 0.5 * (x[i] + x[i - 1]) * (t[i] - t[i - 1]);
  return out;
}

/** Solves the normal equations of min ‖A x − b‖ for columns `cols` (small n, Gaussian elimination). */
function leastSquares(cols: readonly Float64Array[], b: Float64Array): Float64Array | null {
  const n = cols.length;
  const M = Array.from({ length: n }, () => new Float64Array(n + 1));
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let k = 0; k < b.length; k++) s += cols[i][k] * cols[j][k];
      M[i][j] = s;
    }
    let s = 0;
    for (let k = 0; k < b.length; k++) s += cols[i][k] * b[k];
    M[i][n] = s;
  }
  return solve(M);
}

/** Gaussian elimination with partial pivoting on an augmented n×(n+1) matrix (modified). */
function solve(M: Float64Array[]): Float64Array | null {
  const n = M.length;
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    if (!(Math.abs(M[p][c]) > 1e-300)) return null;
    [M[c], M[p]] = [M[p], M[c]];
    for (let r = c + 1; r < n; r++) {
      const f = M[r][c] / M[c][c];
      for (let k = c; k <= n; k++) M[r][k] -= f * M[c][k];
    }
  }
  const x = new Float64Array(n);
  for (let r = n - 1; r >= 0; r--) {
    let s = M[r][n];
    for (let k = r + 1; k < n; k++) s -= M[r][k] * x[k];
    x[r] = s / M[r][r];
  }
  return x;
}

/**
 * K-T response to δ linear between samples, exact: heading and rate of turn at every sample, from
 * ψ(t0) = psi0, r(t0) = r0.
 */
export function simulateKt(
  t: ArrayLike<number>,
  rudderRad: ArrayLike<number>,
  kPerS: number,
  tS: number,
  psi0: number,
  r0: number,
  outPsi = new Float64Array(t.length),
  outR = new Float64Array(t.length),
): { headingRad: Float64Array; rotRadPerS: Float64Array } {
  outPsi[0] = psi0;
  outR[0] = r0;
  for (let k = 0; k + 1 < t.length; k++) {
    const h = t[k + 1] - t[k];
    const u0 = rudderRad[k];
    const s = (rudderRad[k + 1] - u0) / h;
    const e = Math.exp(-h / tS);
    const c = outR[k] - kPerS * (u0 - tS * s); // r − r_p at the start of the interval
    outR[k + 1] = kPerS * (rudderRad[k + 1] - tS * s) + c * e;
    outPsi[k + 1] = outPsi[k] + kPerS * (u0 * h + 0.5 * s * h * h - tS * s * h) + c * tS * (1 - e);
  }
  return { headingRad: outPsi, rotRadPerS: outR };
}

function check(input: IdentifyInput): number {
  const n = input.tS.length;
  if (n < 10) throw new RangeError('identify: needs at least 10 samples');
  if (input.rudderRad.length !== n) throw new RangeError('identify: rudderRad and tS differ in length');
  if (!input.headingRad && !input.rotRadPerS) throw new RangeError('identify: give headingRad or rotRadPerS');
  if (input.headingRad && input.headingRad.length !== n)
    throw new RangeError('identify: headingRad and tS differ in length');
  if (input.rotRadPerS && input.rotRadPerS.length !== n)
    throw new RangeError('identify: rotRadPerS and tS differ in length');
  if (!(input.lengthM > 0)) throw new RangeError('identify: lengthM must be > 0');
  if (!(input.speedMps > 0)) throw new RangeError('identify: speedMps must be > 0');
  for (let i = 1; i < n; i++)
    if (!(input.tS[i] > input.tS[i - 1])) throw new RangeError('identify: tS must increase');
  let any = false;
  for (let i = 0; i < n; i++) if (input.rudderRad[i] !== 0) any = true;
  if (!any) throw new RangeError('identify: the rudder never moved; K and T cannot be identified');
  return n;
}

/** Fits K and T (and K′, T′) to a recorded run. Throws RangeError when the record cannot give them. */
export function identifyKT(input: IdentifyInput): KtFit {
  const n = check(input);
  const t = input.tS;
  const d = input.rudderRad;
  const psi = input.headingRad ? unwrapHeadings(input.headingRad) : null;
  const rot = input.rotRadPerS ?? null;
  let dMin = Infinity;
  let dMax = -Infinity;
  for (let i = 0; i < n; i++) {
    dMin = Math.min(dMin, d[i]);
    dMax = Math.max(dMax, d[i]);
  }
  const twoSided = dMin < -degToRad(0.5) && dMax > degToRad(0.5);
  const fitBias = input.fitBias ?? twoSided;
  const warnings: string[] = [];
  if (!twoSided)
    warnings.push(
      'The rudder was on one side only: K and the neutral-rudder offset δ0 cannot be told apart, so δ0 is ' +
        'held at 0. A zig-zag identifies K and T better.',
    );
  if (!(dMax - dMin > degToRad(0.5))) warnings.push('The rudder hardly moved: K is poorly determined.');
  const Id = cumTrapz(t, d);
  let kLin: number;
  let tLin: number;
  let r0Lin: number;
  let b0Lin = 0;
  if (rot) {
    const Ir = cumTrapz(t, rot);
    const b = new Float64Array(n);
    const negIr = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      b[i] = rot[i] - rot[0];
      negIr[i] = -Ir[i];
    }
    const negT = Float64Array.from(t, (ti) => -(ti - t[0]));
    const x = leastSquares(fitBias ? [Id, negIr, negT] : [Id, negIr], b);
    tLin = x ? 1 / x[1] : NaN;
    kLin = x ? x[0] * tLin : NaN;
    r0Lin = rot[0];
    b0Lin = x && fitBias ? (x[2] * tLin) / kLin : 0;
  } else {
    const p = psi as Float64Array;
    const dp = new Float64Array(n);
    for (let i = 0; i < n; i++) dp[i] = p[i] - p[0];
    const Ip = cumTrapz(t, dp);
    const IId = cumTrapz(t, Id);
    const tt = new Float64Array(n);
    const negIId = new Float64Array(n);
    const b = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      tt[i] = -(t[i] - t[0]);
      negIId[i] = -IId[i];
      b[i] = -Ip[i];
    }
    const halfT2 = Float64Array.from(t, (ti) => 0.5 * (ti - t[0]) ** 2);
    const x = leastSquares(fitBias ? [dp, tt, negIId, halfT2] : [dp, tt, negIId], b);
    tLin = x ? x[0] : NaN;
    r0Lin = x ? x[1] / x[0] : NaN;
    kLin = x ? x[2] : NaN;
    b0Lin = x && fitBias ? x[3] / x[2] : 0;
  }

  // Gauss–Newton on (K, T, r0, δ0) against the recorded heading (preferred) or rate of turn.
  const NP = 4;
  const dEff = new Float64Array(n);
  const target = psi ?? (rot as ArrayLike<number>);
  const useHeading = psi !== null;
  const psi0 = psi ? psi[0] : 0;
  const simPsi = new Float64Array(n);
  const simR = new Float64Array(n);
  const resid = (q: readonly number[], out: Float64Array): number => {
    for (let i = 0; i < n; i++) dEff[i] = d[i] - q[3];
    simulateKt(t, dEff, q[0], q[1], psi0, q[2], simPsi, simR);
    const y = useHeading ? simPsi : simR;
    let ss = 0;
    for (let i = 0; i < n; i++) {
      out[i] = target[i] - y[i];
      ss += out[i] * out[i];
    }
    return ss;
  };
  let p = [kLin, tLin, rot ? rot[0] : r0Lin, Number.isFinite(b0Lin) ? b0Lin : 0];
  if (!(tLin > 0) || !Number.isFinite(kLin) || !Number.isFinite(p[2])) {
    // No stable linear estimate (e.g. a course-unstable ship): start from the best K for each of a
    // few T, with r0 = 0 (the response is linear in K then).
    const L0 = input.lengthM / input.speedMps;
    let best = Infinity;
    for (const tp of [0.25, 0.5, 1, 2, 4, 8, 16, 32]) {
      const unit = simulateKt(t, d, 1, tp * L0, 0, 0);
      const g = useHeading ? unit.headingRad : unit.rotRadPerS;
      const off = useHeading ? psi0 : 0;
      let num = 0;
      let den = 0;
      for (let i = 0; i < n; i++) {
        num += g[i] * (target[i] - off);
        den += g[i] * g[i];
      }
      const k = den > 0 ? num / den : 0;
      let e = 0;
      for (let i = 0; i < n; i++) e += (target[i] - off - k * g[i]) ** 2;
      if (e < best) {
        best = e;
        p = [k, tp * L0, 0, 0];
      }
    }
  }
  const res = new Float64Array(n);
  const jac = Array.from({ length: NP }, () => new Float64Array(n));
  const tmp = new Float64Array(n);
  let ss = resid(p, res);
  let lambda = 1e-3;
  let converged = false;
  for (let iter = 0; iter < 50 && !converged; iter++) {
    for (let j = 0; j < NP; j++) {
      const h = j >= 2 ? Math.max(1e-9, Math.abs(p[j]) * 1e-6) : Math.abs(p[j]) * 1e-6 + 1e-12;
      const q = p.slice();
      q[j] += h;
      resid(q, tmp);
      // J = ∂(model)/∂p = −∂(residual)/∂p
      for (let i = 0; i < n; i++) jac[j][i] = (res[i] - tmp[i]) / h;
    }
    // Levenberg–Marquardt step: (JᵀJ + λ diag) δ = Jᵀ res
    const M = Array.from({ length: NP }, () => new Float64Array(NP + 1));
    for (let a = 0; a < NP; a++) {
      for (let b = 0; b < NP; b++) {
        let s = 0;
        for (let i = 0; i < n; i++) s += jac[a][i] * jac[b][i];
        M[a][b] = s;
      }
      let s = 0;
      for (let i = 0; i < n; i++) s += jac[a][i] * res[i];
      M[a][NP] = s;
    }
    if (!fitBias) {
      // δ0 held at 0: its row becomes "step = 0".
      M[3].fill(0);
      for (let a = 0; a < NP; a++) M[a][3] = 0;
      M[3][3] = 1;
    }
    let improved = false;
    for (let tries = 0; tries < 10 && !improved; tries++) {
      const A = M.map((row, a) => {
        const r = Float64Array.from(row);
        r[a] *= 1 + lambda;
        return r;
      });
      const step = solve(A);
      if (!step) break;
      const q = p.map((v, j) => v + step[j]);
      if (!(q[1] > 0)) {
        lambda *= 10;
        continue;
      }
      const ss2 = resid(q, tmp);
      if (ss2 < ss) {
        const rel = (ss - ss2) / (ss + 1e-300);
        p = q;
        ss = ss2;
        res.set(tmp);
        lambda = Math.max(lambda / 10, 1e-12);
        improved = true;
        if (rel < 1e-14) converged = true;
      } else lambda *= 10;
    }
    if (!improved) break;
  }
  const [K, T, r0, bias] = p;
  for (let i = 0; i < n; i++) dEff[i] = d[i] - bias;
  const fit = simulateKt(t, dEff, K, T, psi0, r0);
  let rmsH: number | null = null;
  let maxH: number | null = null;
  if (psi) {
    let s = 0;
    let m = 0;
    for (let i = 0; i < n; i++) {
      const e = Math.abs(psi[i] - fit.headingRad[i]);
      s += e * e;
      if (e > m) m = e;
    }
    rmsH = radToDeg(Math.sqrt(s / n));
    maxH = radToDeg(m);
  }
  let rmsR: number | null = null;
  if (rot) {
    let s = 0;
    for (let i = 0; i < n; i++) s += (rot[i] - fit.rotRadPerS[i]) ** 2;
    rmsR = radToDeg(Math.sqrt(s / n));
  }
  if (rmsH !== null && rmsH > 1)
    warnings.push(
      `The first-order K-T model fits this run poorly (RMS heading error ${rmsH.toFixed(1)}°): the response is ` +
        'nonlinear or the speed changed (e.g. speed loss in a tight turn), so K′ and T′ describe it only roughly.',
    );
  if (!(T > 0) || T > 0.5 * (t[n - 1] - t[0]))
    warnings.push(
      'T is long compared with the record: T (and K) are poorly determined; record a longer run.',
    );
  const L = input.lengthM;
  const U = input.speedMps;
  return {
    kPerS: K,
    tS: T,
    kPrime: (K * L) / U,
    tPrime: (T * U) / L,
    r0RadPerS: r0,
    rudderBiasDeg: radToDeg(bias),
    biasFitted: fitBias,
    warnings,
    fittedTo: useHeading ? 'heading' : 'rateOfTurn',
    linear: { kPerS: kLin, tS: tLin },
    rmsHeadingErrorDeg: rmsH,
    maxHeadingErrorDeg: maxH,
    rmsRotErrorDegPerS: rmsR,
    samples: n,
    fitted: fit,
  };
}
