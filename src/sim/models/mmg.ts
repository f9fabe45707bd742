/**
 * MMG standard method for 3-DOF (surge, sway, yaw) ship manoeuvring in calm deep water:
 *
 *   H. Yasukawa & Y. Yoshimura (2015), "Introduction of MMG standard method for ship maneuvering
 *   predictions", J. Mar. Sci. Technol. 20:37–52, doi:10.1007/s00773-014-0293-y.
 *   (Equation forms checked against the shipmmg package, ShipMMG/shipmmg, shipmmg/mmg_3dof.py.)
 *
 * Conventions: the MMG standard's body axes are x forward, y to starboard, z down, origin at
 * midship, r positive clockwise seen from above, δ positive = starboard rudder — the same as ours
 * (sim/ship.ts), so no sign is flipped. Check: δ > 0 ⇒ α_R > 0 ⇒ F_N > 0 ⇒ Y_R < 0 (the stern is
 * pushed to port) and N_R = −(x_R + a_H x_H)F_N cos δ > 0 since x_R + a_H x_H < 0 ⇒ r > 0.
 *
 * State: [north m, east m, ψ rad, r rad/s, u m/s, v_m m/s] with u surge and v_m sway at midship.
 *   ṅ = u cos ψ − v_m sin ψ,  ė = u sin ψ + v_m cos ψ,  ψ̇ = r
 *
 * Motion equations at midship (paper eq. 4), x_G = centre of gravity forward of midship:
 *   (m + m_x) u̇ − (m + m_y) v_m r − x_G m r² = X_H + X_R + X_P
 *   (m + m_y) v̇_m + (m + m_x) u r + x_G m ṙ = Y_H + Y_R
 *   (I_zG + x_G² m + J_z) ṙ + x_G m (v̇_m + u r) = N_H + N_R
 *
 * Hull (eq. 8): U = √(u² + v_m²), v′ = v_m/U, r′ = rL/U, β = atan2(−v_m, u)
 *   X_H = ½ρLdU² (−R′_0 + X′_vv v′² + X′_vr v′r′ + X′_rr r′² + X′_vvvv v′⁴)
 *   Y_H = ½ρLdU² (Y′_v v′ + Y′_r r′ + Y′_vvv v′³ + Y′_vvr v′²r′ + Y′_vrr v′r′² + Y′_rrr r′³)
 *   N_H = ½ρL²dU² (N′_v v′ + N′_r r′ + N′_vvv v′³ + N′_vvr v′²r′ + N′_vrr v′r′² + N′_rrr r′³)
 *
 * Propeller (eqs. 9–16): X_P = (1 − t_P) ρ n² D_P⁴ K_T(J_P), K_T = k_0 + k_1 J_P + k_2 J_P²,
 *   J_P = u(1 − w_P)/(n D_P), β_P = β − x′_P r′,
 *   (1 − w_P) = (1 − w_P0)·[1 + (1 − exp(−C_1|β_P|))(C_2 − 1)],  C_2 = C_2⁺ (β_P > 0), C_2⁻ (β_P ≤ 0).
 *
 * Rudder (eqs. 17–26): F_N = ½ρA_R U_R² f_α sin α_R, α_R = δ − atan2(v_R, u_R), U_R² = u_R² + v_R²,
 *   v_R = U γ_R β_R, β_R = β − l′_R r′, γ_R = γ_R⁺ (β_R > 0), γ_R⁻ (β_R ≤ 0),
 *   u_R = ε u (1 − w_P) √(η{1 + κ(√(1 + 8K_T/(πJ_P²)) − 1)}² + (1 − η)),  η = D_P/H_R,
 *   X_R = −(1 − t_R) F_N sin δ,  Y_R = −(1 + a_H) F_N cos δ,  N_R = −(x_R + a_H x_H) F_N cos δ.
 * u_R is evaluated in the algebraically identical form, with u_P = u(1 − w_P),
 *   u_R = ε √(η[(1 − κ)u_P + κ√(u_P² + 8K_T n²D_P²/π)]² + (1 − η)u_P²),
 * which stays finite as J_P → 0.
 *
 * The asymmetry of a single right-handed propeller enters only through γ_R⁺ ≠ γ_R⁻ and
 * C_2⁺ ≠ C_2⁻; with γ_R⁺ = γ_R⁻ and C_2⁺ = C_2⁻ the model is exactly port/starboard symmetric.
 *
 * Full Ahead propeller revolutions are solved in closed form (K_T is quadratic in J) so that the
 * surge equation balances at u = U, v = r = δ = 0: (1 − t_P)ρn²D⁴K_T(J) = ½ρLdU²R′_0. The world
 * may change the revolutions between steps (engine orders, sim/models/engine.ts; `setPropRevs`).
 *
 * Astern (engine orders full/half/slow/dead slow astern, sim/models/engine.ts): the MMG standard method's
 * propeller model is fitted for the first quadrant only (n > 0, J ≥ 0), and no four-quadrant
 * open-water data of the KVLCC2 propeller (nor of any propeller, as tables) was available to this
 * project. So astern is a stated simplification, not a measured model:
 *   - n < 0: X_P = (1 − t_P) ρ n² D⁴ K_T,astern with K_T,astern = −ASTERN_THRUST_RATIO·k_0, a
 *     constant: the reversed screw's bollard thrust coefficient, taken as 0.6 of the ahead one
 *     (k_0 = K_T at J = 0). The ratio is a representative figure for fixed-pitch propellers
 *     working astern (the blade sections meet the flow with their trailing edge); the Wageningen
 *     B-series four-quadrant measurements (van Lammeren, van Manen & Oosterveld 1969, "The
 *     Wageningen B-screw series", Trans. SNAME 77; the C_T*(β) curves near β = 180°/360°) put
 *     it between about 0.5 and 0.8 depending on pitch. The dependence of the astern thrust on the
 *     ship's headway (second quadrant) is neglected: thrust ∝ n² only.
 *   - n < 0: the rudder gets no propeller slipstream (u_R = ε u_P): the reversed screw throws
 *     its race forward, away from the rudder.
 *   - No transverse thrust ("paddle-wheel" effect of a right-handed screw going astern).
 *   - u < 0 (sternway): the resistance term −R′_0 U² changes sign with u (it opposes the
 *     motion), and the wake and rudder see the flow angle of the mirrored motion
 *     β = atan2(−v_m, |u|). The other hull derivatives are used as they are: the MMG standard
 *     method is for headway, so sternway on the page is a coarse picture only.
 * With n ≥ 0 and u ≥ 0 none of this is evaluated: results ahead are bit for bit unchanged.
 *
 * Environment (sim/world/world.ts sets it per step with `setAmbient`): u and v_m are velocities through
 * the water, so a current changes no hydrodynamic force — the world adds it to the motion over
 * the ground. Wind (when the model has a windage, sim/environment/wind.ts): Isherwood's loads from the
 * apparent wind (true wind minus the ship's velocity over ground, in body axes) less the loads of
 * still air on the moving ship, which R′_0 and the calm-water revolutions already account for —
 * so zero wind adds exactly nothing and a wind's effect starts from zero.
 * SI units throughout (m, s, rad, kg, N); primed coefficients are non-dimensional as in the paper
 * (forces by ½ρLdU², moments by ½ρL²dU², masses by ½ρL²d, inertia by ½ρL⁴d).
 */
import { type MmgParams, validateMmgParams } from './mmgParams';
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R, type ShipModel } from '../ship';
import { ParameterError, requirePositive } from '../validation';
import type { IsherwoodWind } from '../environment/wind';

export { MMG_PARAM_KEYS, type MmgParams, validateMmgParams } from './mmgParams';

export const IDX_U = 4;
export const IDX_V = 5;

/** Astern bollard thrust over ahead bollard thrust at the same |n| (see the header). */
export const ASTERN_THRUST_RATIO = 0.6;

/** The force breakdown at one state (N, N·m), for readouts and tests. */
export interface MmgForces {
  readonly xHullN: number;
  readonly xRudderN: number;
  readonly xPropN: number;
  readonly yHullN: number;
  readonly yRudderN: number;
  readonly nHullNm: number;
  readonly nRudderNm: number;
  /** Rudder normal force F_N, N. */
  readonly rudderNormalN: number;
  /** Effective rudder inflow angle α_R, rad. */
  readonly rudderInflowRad: number;
  /** Propeller advance ratio J_P (–) and wake fraction w_P (–). */
  readonly advanceRatio: number;
  readonly wakeFraction: number;
  readonly thrustN: number;
}

export interface MmgOptions {
  /** Approach speed U, m/s (> 0): the initial surge speed and the speed n is solved for. */
  readonly speedMps: number;
  /** Propeller revolutions, 1/s; omit to solve them for `speedMps` on a straight course. */
  readonly propRevPerS?: number;
  /** Above-water geometry for wind loads; omit for a ship the wind does not act on. */
  readonly wind?: IsherwoodWind;
}

/**
 * Propeller revolutions n (1/s) at which the surge forces balance at u = U, v = r = δ = 0:
 * (1 − t_P) n² D⁴ K_T(J) = ½ L d U² R′_0 with J = U(1 − w_P0)/(nD) — a quadratic in n.
 */
export function solvePropRevs(p: MmgParams, speedMps: number): number {
  requirePositive('speedMps', speedMps);
  const D = p.propDiameterM;
  const a = (speedMps * (1 - p.wP0)) / D; // n·J, 1/s
  const c = (0.5 * p.lengthM * p.draftM * speedMps * speedMps * p.r0Prime) / ((1 - p.tP) * D ** 4);
  // k0 n² + k1 a n + (k2 a² − c) = 0, take the positive root.
  const A = p.kt0;
  const B = p.kt1 * a;
  const C = p.kt2 * a * a - c;
  const disc = B * B - 4 * A * C;
  if (!(disc >= 0)) throw new ParameterError('kt0', 'no propeller revolutions hold this speed', p.kt0);
  const n = (-B + Math.sqrt(disc)) / (2 * A);
  if (!(n > 0))
    throw new ParameterError('r0Prime', 'no positive propeller revolutions hold this speed', p.r0Prime);
  return n;
}

export class MmgModel implements ShipModel {
  readonly type = 'mmg';
  readonly stateSize = 6;
  readonly supportsAstern = true;
  readonly lengthM: number;
  /** Approach speed, m/s. */
  readonly approachSpeedMps: number;
  /** Full Ahead propeller revolutions, 1/s (solved for the approach speed, or given). */
  readonly fullRevPerS: number;
  /** Wind loads model (null: the wind does not act on this ship). */
  readonly wind: IsherwoodWind | null;
  private n: number;
  // Ambient: true wind and current over ground (north/east, m/s), set by the world per step.
  private windN = 0;
  private windE = 0;
  private curN = 0;
  private curE = 0;

  // Dimensional constants, computed once.
  private readonly m: number;
  private readonly mx: number;
  private readonly my: number;
  private readonly izzTotal: number; // I_zG + x_G² m + J_z
  private readonly xGm: number; // x_G m
  private readonly det: number; // (m + m_y)(I_zG + x_G² m + J_z) − (x_G m)²
  private readonly halfRhoLd: number;
  private readonly eta: number;
  private readonly xRHm: number; // x_R + a_H x_H, m
  private thrustConst: number; // ρ n² D⁴
  private readonly halfRhoAf: number; // ½ ρ A_R f_α
  private jetConst: number; // 8 n² D² / π

  // Scratch outputs of the last force evaluation (no allocation in the hot path).
  private fX = 0;
  private fY = 0;
  private fN = 0;
  private last: MmgForces | null = null;

  constructor(
    readonly params: MmgParams,
    options: MmgOptions,
  ) {
    validateMmgParams(params);
    requirePositive('speedMps', options.speedMps);
    const p = params;
    this.lengthM = p.lengthM;
    this.approachSpeedMps = options.speedMps;
    if (options.propRevPerS !== undefined) requirePositive('propRevPerS', options.propRevPerS);
    this.fullRevPerS = options.propRevPerS ?? solvePropRevs(p, options.speedMps);
    this.n = this.fullRevPerS;
    this.wind = options.wind ?? null;
    const L = p.lengthM;
    const d = p.draftM;
    const rho = p.rhoKgPerM3;
    this.m = rho * p.displacementM3;
    const halfRhoL2d = 0.5 * rho * L * L * d;
    this.mx = p.mxPrime * halfRhoL2d;
    this.my = p.myPrime * halfRhoL2d;
    const jz = p.jzPrime * halfRhoL2d * L * L;
    const izG = this.m * (p.kzzOverL * L) ** 2;
    this.izzTotal = izG + p.xGM * p.xGM * this.m + jz;
    this.xGm = p.xGM * this.m;
    this.det = (this.m + this.my) * this.izzTotal - this.xGm * this.xGm;
    this.halfRhoLd = 0.5 * rho * L * d;
    this.eta = p.propDiameterM / p.rudderSpanM;
    this.xRHm = (p.xRPrime + p.aH * p.xHPrime) * L;
    const n = this.n;
    const D = p.propDiameterM;
    this.thrustConst = rho * n * n * D ** 4;
    this.halfRhoAf = 0.5 * rho * p.rudderAreaM2 * p.fAlpha;
    this.jetConst = (8 * n * n * D * D) / Math.PI;
  }

  /** Propeller revolutions in use, 1/s. */
  get propRevPerS(): number {
    return this.n;
  }

  /** Sets the propeller revolutions (1/s; negative = astern) for the following derivative evaluations. */
  setPropRevs(n: number): void {
    if (n === this.n) return;
    if (!Number.isFinite(n)) throw new ParameterError('propRevPerS', 'must be finite', n);
    const D = this.params.propDiameterM;
    this.n = n;
    this.thrustConst = this.params.rhoKgPerM3 * n * n * D ** 4;
    this.jetConst = (8 * n * n * D * D) / Math.PI;
  }

  /** True wind and current over ground at the ship (north/east, m/s), until set again. */
  setAmbient(
    windNorthMps: number,
    windEastMps: number,
    currentNorthMps: number,
    currentEastMps: number,
  ): void {
    this.windN = windNorthMps;
    this.windE = windEastMps;
    this.curN = currentNorthMps;
    this.curE = currentEastMps;
  }

  initState(out: Float64Array, headingRad: number): void {
    out[IDX_NORTH] = 0;
    out[IDX_EAST] = 0;
    out[IDX_PSI] = headingRad;
    out[IDX_R] = 0;
    out[IDX_U] = this.approachSpeedMps;
    out[IDX_V] = 0;
  }

  /** X, Y, N into fX, fY, fN; with `record` also the breakdown into `last`. */
  private computeForces(u: number, v: number, r: number, delta: number, record: boolean): void {
    const p = this.params;
    const L = p.lengthM;
    const U2 = u * u + v * v;
    const U = Math.sqrt(U2);
    let vp = 0;
    let rp = 0;
    let beta = 0;
    if (U > 0) {
      vp = v / U;
      rp = (r * L) / U;
      // Sternway: the wake and rudder see the mirrored flow angle (header, "Astern").
      beta = u >= 0 ? Math.atan2(-v, u) : Math.atan2(-v, -u);
    }
    // Hull.
    const q = this.halfRhoLd * U2;
    const vp2 = vp * vp;
    const rp2 = rp * rp;
    const xH =
      q *
      ((u >= 0 ? -p.r0Prime : p.r0Prime) +
        p.xvvPrime * vp2 +
        p.xvrPrime * vp * rp +
        p.xrrPrime * rp2 +
        p.xvvvvPrime * vp2 * vp2);
    const yH =
      q *
      (p.yvPrime * vp +
        p.yrPrime * rp +
        p.yvvvPrime * vp2 * vp +
        p.yvvrPrime * vp2 * rp +
        p.yvrrPrime * vp * rp2 +
        p.yrrrPrime * rp2 * rp);
    const nH =
      q *
      L *
      (p.nvPrime * vp +
        p.nrPrime * rp +
        p.nvvvPrime * vp2 * vp +
        p.nvvrPrime * vp2 * rp +
        p.nvrrPrime * vp * rp2 +
        p.nrrrPrime * rp2 * rp);
    // Propeller.
    const betaP = beta - p.xPPrime * rp;
    const c2 = betaP > 0 ? p.c2Plus : p.c2Minus;
    const oneMinusWP = (1 - p.wP0) * (1 + (1 - Math.exp(-p.c1 * Math.abs(betaP))) * (c2 - 1));
    const uP = u * oneMinusWP;
    const n = this.propRevPerS;
    const J = n !== 0 ? uP / (n * p.propDiameterM) : 0;
    const astern = n < 0;
    const kT = astern ? -ASTERN_THRUST_RATIO * p.kt0 : p.kt0 + p.kt1 * J + p.kt2 * J * J;
    const thrust = this.thrustConst * kT;
    const xP = (1 - p.tP) * thrust;
    // Rudder (astern: no slipstream on the rudder).
    let uR: number;
    if (astern) uR = p.epsilon * uP;
    else {
      const jet = uP * uP + this.jetConst * kT;
      const slip = (1 - p.kappa) * uP + p.kappa * Math.sqrt(jet > 0 ? jet : 0);
      const eta = this.eta;
      uR = p.epsilon * Math.sqrt(eta * slip * slip + (1 - eta) * uP * uP);
    }
    const betaR = beta - p.lRPrime * rp;
    const gammaR = betaR > 0 ? p.gammaRPlus : p.gammaRMinus;
    const vR = U * gammaR * betaR;
    const alphaR = delta - Math.atan2(vR, uR);
    const fN = this.halfRhoAf * (uR * uR + vR * vR) * Math.sin(alphaR);
    const cosD = Math.cos(delta);
    const xR = -(1 - p.tR) * fN * Math.sin(delta);
    const yR = -(1 + p.aH) * fN * cosD;
    const nR = -this.xRHm * fN * cosD;
    this.fX = xH + xR + xP;
    this.fY = yH + yR;
    this.fN = nH + nR;
    if (record)
      this.last = {
        xHullN: xH,
        xRudderN: xR,
        xPropN: xP,
        yHullN: yH,
        yRudderN: yR,
        nHullNm: nH,
        nRudderNm: nR,
        rudderNormalN: fN,
        rudderInflowRad: alphaR,
        advanceRatio: J,
        wakeFraction: 1 - oneMinusWP,
        thrustN: thrust,
      };
  }

  /** The force breakdown at state `y` and rudder angle `rudderRad` (allocates; not for the hot loop). */
  forces(y: Float64Array, rudderRad: number): MmgForces {
    this.computeForces(y[IDX_U], y[IDX_V], y[IDX_R], rudderRad, true);
    return this.last as MmgForces;
  }

  derivatives(y: Float64Array, rudderRad: number, dydt: Float64Array): void {
    const psi = y[IDX_PSI];
    const r = y[IDX_R];
    const u = y[IDX_U];
    const v = y[IDX_V];
    this.computeForces(u, v, r, rudderRad, false);
    const c = Math.cos(psi);
    const s = Math.sin(psi);
    if (this.wind && (this.windN !== 0 || this.windE !== 0)) this.addWind(c, s, u, v);
    const m = this.m;
    dydt[IDX_NORTH] = u * c - v * s;
    dydt[IDX_EAST] = u * s + v * c;
    dydt[IDX_PSI] = r;
    dydt[IDX_U] = (this.fX + (m + this.my) * v * r + this.xGm * r * r) / (m + this.mx);
    const yStar = this.fY - (m + this.mx) * u * r;
    const nStar = this.fN - this.xGm * u * r;
    dydt[IDX_V] = (this.izzTotal * yStar - this.xGm * nStar) / this.det;
    dydt[IDX_R] = ((m + this.my) * nStar - this.xGm * yStar) / this.det;
  }

  /** Adds the wind's loads (apparent wind less still air on the moving ship) to fX, fY, fN. */
  private addWind(c: number, s: number, u: number, v: number): void {
    const w = this.wind as IsherwoodWind;
    // Ship velocity over ground in body axes: through the water plus the current.
    const gU = u + this.curN * c + this.curE * s;
    const gV = v - this.curN * s + this.curE * c;
    const wU = this.windN * c + this.windE * s;
    const wV = -this.windN * s + this.windE * c;
    w.loads(wU - gU, wV - gV);
    let x = w.x;
    let y = w.y;
    let n = w.n;
    w.loads(-gU, -gV);
    x -= w.x;
    y -= w.y;
    n -= w.n;
    this.fX += x;
    this.fY += y;
    this.fN += n;
  }

  speedMps(y: Float64Array): number {
    return Math.hypot(y[IDX_U], y[IDX_V]);
  }

  driftRad(y: Float64Array): number {
    return Math.atan2(-y[IDX_V], y[IDX_U]);
  }
}
