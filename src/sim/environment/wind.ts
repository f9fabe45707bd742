/**
 * Wind on a ship's above-water hull (MMG ships): forces and yaw moment by Isherwood's regression
 * for merchant ships,
 *   R. M. Isherwood (1972), "Wind resistance of merchant ships", Trans. RINA 114, 327–338
 *   (coefficients A0–A6, B0–B6, C0–C5 of its Table 3, tabulated every 10° of relative wind angle;
 *   the same table is used in T. I. Fossen (2021), Handbook of Marine Craft Hydrodynamics and
 *   Motion Control, 2nd ed., §10.1, against which these values were checked):
 *
 *   C_X = −(A0 + A1·2A_L/L² + A2·2A_F/B² + A3·L/B + A4·S/L + A5·C/L + A6·M)
 *   C_Y =   B0 + B1·2A_L/L² + B2·2A_F/B² + B3·L/B + B4·S/L + B5·C/L + B6·A_SS/A_L
 *   C_N =   C0 + C1·2A_L/L² + C2·2A_F/B² + C3·L/B + C4·S/L + C5·C/L
 *   X = ½ρ_a V_r² A_F C_X,  |Y| = ½ρ_a V_r² A_L C_Y,  |N| = ½ρ_a V_r² A_L L C_N (about midship)
 *
 * with L length overall, B beam, A_L/A_F lateral/frontal projected areas, A_SS the lateral area
 * of the superstructure, S the perimeter of the lateral projection (without waterline and masts),
 * C the distance of the lateral area's centroid from the bow, M the number of mast groups.
 * V_r, γ_r: speed and angle (0 = from ahead, 90° = from the beam) of the apparent wind.
 * Signs in our frame (sim/ship.ts): a wind from starboard (γ_r > 0) pushes the ship to port
 * (Y = −½ρV²A_L C_Y) and C_N > 0 turns the bow away from it (N = −½ρV²A_L L C_N); a wind from
 * port mirrors both. C_X < 0 with the wind ahead (drag aft). Between table angles: linear.
 *
 * Gusts: the wind speed is V̄ + g·G(t), G(t) = Σ a_k sin(ω_k t + φ_k) over 8 components with
 * periods spread log-uniformly over 5–120 s (the gust band of a marine wind spectrum), phases and
 * period jitter drawn from the scenario's seed (mulberry32), Σ a_k = 1 so |gust| ≤ g. The same
 * gust acts everywhere (spatially uniform) and is a pure function of time: replays are exact.
 */
import { ParameterError, requireFinite, requirePositive } from '../validation';

/** Density of air at 20 °C, kg/m³ (as in Fossen 2021 §10.1). */
export const AIR_DENSITY_KG_PER_M3 = 1.224;

/** A ship's above-water geometry for Isherwood's formulas (metres, m²). */
export interface Windage {
  /** Length overall, m. */
  readonly lengthOverallM: number;
  /** Beam, m. */
  readonly beamM: number;
  /** Lateral projected area A_L, m². */
  readonly lateralAreaM2: number;
  /** Frontal (transverse) projected area A_F, m². */
  readonly frontalAreaM2: number;
  /** Lateral projected area of the superstructure A_SS, m². */
  readonly superstructureAreaM2: number;
  /** Perimeter of the lateral projection, without waterline and slender bodies, m. */
  readonly perimeterM: number;
  /** Distance of the lateral area's centroid from the bow, m. */
  readonly centroidFromBowM: number;
  /** Distinct groups of masts or king posts seen in lateral projection. */
  readonly mastGroups: number;
}

// Isherwood (1972) Table 3: rows at γ_r = 0°, 10°, …, 180°.
// prettier-ignore
const A = [
  [2.152, -5.0, 0.243, -0.164, 0, 0, 0],
  [1.714, -3.33, 0.145, -0.121, 0, 0, 0],
  [1.818, -3.97, 0.211, -0.143, 0, 0, 0.033],
  [1.965, -4.81, 0.243, -0.154, 0, 0, 0.041],
  [2.333, -5.99, 0.247, -0.19, 0, 0, 0.042],
  [1.726, -6.54, 0.189, -0.173, 0.348, 0, 0.048],
  [0.913, -4.68, 0, -0.104, 0.482, 0, 0.052],
  [0.457, -2.88, 0, -0.068, 0.346, 0, 0.043],
  [0.341, -0.91, 0, -0.031, 0, 0, 0.032],
  [0.355, 0, 0, 0, -0.247, 0, 0.018],
  [0.601, 0, 0, 0, -0.372, 0, -0.02],
  [0.651, 1.29, 0, 0, -0.582, 0, -0.031],
  [0.564, 2.54, 0, 0, -0.748, 0, -0.024],
  [-0.142, 3.58, 0, 0.047, -0.7, 0, -0.028],
  [-0.677, 3.64, 0, 0.069, -0.529, 0, -0.032],
  [-0.723, 3.14, 0, 0.064, -0.475, 0, -0.032],
  [-2.148, 2.56, 0, 0.081, 0, 1.27, -0.027],
  [-2.707, 3.97, -0.175, 0.126, 0, 1.81, 0],
  [-2.529, 3.76, -0.174, 0.128, 0, 1.55, 0],
];
// prettier-ignore
const B = [
  [0, 0, 0, 0, 0, 0, 0],
  [0.096, 0.22, 0, 0, 0, 0, 0],
  [0.176, 0.71, 0, 0, 0, 0, 0],
  [0.225, 1.38, 0, 0.023, 0, -0.29, 0],
  [0.329, 1.82, 0, 0.043, 0, -0.59, 0],
  [1.164, 1.26, 0.121, 0, -0.242, -0.95, 0],
  [1.163, 0.96, 0.101, 0, -0.177, -0.88, 0],
  [0.916, 0.53, 0.069, 0, 0, -0.65, 0],
  [0.844, 0.55, 0.082, 0, 0, -0.54, 0],
  [0.889, 0, 0.138, 0, 0, -0.66, 0],
  [0.799, 0, 0.155, 0, 0, -0.55, 0],
  [0.797, 0, 0.151, 0, 0, -0.55, 0],
  [0.996, 0, 0.184, 0, -0.212, -0.66, 0.34],
  [1.014, 0, 0.191, 0, -0.28, -0.69, 0.44],
  [0.784, 0, 0.166, 0, -0.209, -0.53, 0.38],
  [0.536, 0, 0.176, -0.029, -0.163, 0, 0.27],
  [0.251, 0, 0.106, -0.022, 0, 0, 0],
  [0.125, 0, 0.046, -0.012, 0, 0, 0],
  [0, 0, 0, 0, 0, 0, 0],
];
// prettier-ignore
const C = [
  [0, 0, 0, 0, 0, 0],
  [0.0596, 0.061, 0, 0, 0, -0.074],
  [0.1106, 0.204, 0, 0, 0, -0.17],
  [0.2258, 0.245, 0, 0, 0, -0.38],
  [0.2017, 0.457, 0, 0.0067, 0, -0.472],
  [0.1759, 0.573, 0, 0.0118, 0, -0.523],
  [0.1925, 0.48, 0, 0.0115, 0, -0.546],
  [0.2133, 0.315, 0, 0.0081, 0, -0.526],
  [0.1827, 0.254, 0, 0.0053, 0, -0.443],
  [0.2627, 0, 0, 0, 0, -0.508],
  [0.2102, 0, -0.0195, 0, 0.0335, -0.492],
  [0.1567, 0, -0.0258, 0, 0.0497, -0.457],
  [0.0801, 0, -0.0311, 0, 0.074, -0.396],
  [-0.0189, 0, -0.0488, 0.0101, 0.1128, -0.42],
  [0.0256, 0, -0.0422, 0.01, 0.0889, -0.463],
  [0.0552, 0, -0.0381, 0.0109, 0.0689, -0.476],
  [0.0881, 0, -0.0306, 0.0091, 0.0366, -0.415],
  [0.0851, 0, -0.0122, 0.0025, 0, -0.22],
  [0, 0, 0, 0, 0, 0],
];

export function validateWindage(w: Windage): void {
  for (const k of [
    'lengthOverallM',
    'beamM',
    'lateralAreaM2',
    'frontalAreaM2',
    'perimeterM',
    'centroidFromBowM',
  ] as const)
    requirePositive(`windage.${k}`, w[k]);
  requireFinite('windage.superstructureAreaM2', w.superstructureAreaM2);
  requireFinite('windage.mastGroups', w.mastGroups);
  if (w.superstructureAreaM2 < 0 || w.superstructureAreaM2 > w.lateralAreaM2)
    throw new ParameterError(
      'windage.superstructureAreaM2',
      'must be within 0…lateralAreaM2',
      w.superstructureAreaM2,
    );
}

/** A ship's wind coefficients C_X, C_Y, C_N at every table angle, and the loads they give. */
export class IsherwoodWind {
  private readonly cx = new Float64Array(19);
  private readonly cy = new Float64Array(19);
  private readonly cn = new Float64Array(19);
  private readonly halfRhoAf: number;
  private readonly halfRhoAl: number;
  private readonly halfRhoAlL: number;
  /** Loads of the last `loads` call: surge N, sway N, yaw N·m (our frame). */
  x = 0;
  y = 0;
  n = 0;

  constructor(readonly windage: Windage) {
    validateWindage(windage);
    const w = windage;
    const L = w.lengthOverallM;
    const terms = [
      (2 * w.lateralAreaM2) / (L * L),
      (2 * w.frontalAreaM2) / (w.beamM * w.beamM),
      L / w.beamM,
      w.perimeterM / L,
      w.centroidFromBowM / L,
    ];
    for (let k = 0; k < 19; k++) {
      const a = A[k];
      const b = B[k];
      const c = C[k];
      let sx = a[0];
      let sy = b[0];
      let sn = c[0];
      for (let j = 0; j < 5; j++) {
        sx += a[j + 1] * terms[j];
        sy += b[j + 1] * terms[j];
        sn += c[j + 1] * terms[j];
      }
      this.cx[k] = -(sx + a[6] * w.mastGroups);
      this.cy[k] = sy + (b[6] * w.superstructureAreaM2) / w.lateralAreaM2;
      this.cn[k] = sn;
    }
    this.halfRhoAf = 0.5 * AIR_DENSITY_KG_PER_M3 * w.frontalAreaM2;
    this.halfRhoAl = 0.5 * AIR_DENSITY_KG_PER_M3 * w.lateralAreaM2;
    this.halfRhoAlL = this.halfRhoAl * L;
  }

  /** C_X, C_Y, C_N at |γ_r| (rad, 0…π), linear between the 10° rows. */
  coefficients(gammaAbsRad: number): [number, number, number] {
    const f = Math.min(18, Math.max(0, (gammaAbsRad * 180) / Math.PI / 10));
    const k = Math.min(17, Math.floor(f));
    const t = f - k;
    const lerp = (a: Float64Array) => a[k] + (a[k + 1] - a[k]) * t;
    return [lerp(this.cx), lerp(this.cy), lerp(this.cn)];
  }

  /**
   * Loads in the body frame (into x, y, n) from the apparent wind — the air's velocity relative
   * to the ship in body axes (aU forward, aV to starboard), m/s.
   */
  loads(aU: number, aV: number): void {
    const v2 = aU * aU + aV * aV;
    if (!(v2 > 0)) {
      this.x = this.y = this.n = 0;
      return;
    }
    // The wind comes from the opposite of where the air goes: γ_r from the bow, + from starboard.
    const gamma = Math.atan2(-aV, -aU);
    const g = Math.abs(gamma);
    const f = Math.min(18, (g * 180) / Math.PI / 10);
    const k = Math.min(17, Math.floor(f));
    const t = f - k;
    const cx = this.cx[k] + (this.cx[k + 1] - this.cx[k]) * t;
    const cy = this.cy[k] + (this.cy[k + 1] - this.cy[k]) * t;
    const cn = this.cn[k] + (this.cn[k + 1] - this.cn[k]) * t;
    const side = gamma > 0 ? 1 : gamma < 0 ? -1 : 0;
    this.x = this.halfRhoAf * v2 * cx;
    this.y = -side * this.halfRhoAl * v2 * cy;
    this.n = -side * this.halfRhoAlL * v2 * cn;
  }
}

/** mulberry32: a small seeded PRNG (pure; no Math.random in sim/). Returns numbers in [0, 1). */
export function mulberry32(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const GUST_COMPONENTS = 8;
const GUST_PERIOD_MIN_S = 5;
const GUST_PERIOD_MAX_S = 120;

/** The true wind: from a direction, mean speed plus seeded gusts (see the header). */
export class WindField {
  private readonly omega = new Float64Array(GUST_COMPONENTS);
  private readonly phase = new Float64Array(GUST_COMPONENTS);

  constructor(
    /** Direction the wind blows FROM, rad clockwise from north. */
    readonly fromRad: number,
    readonly meanMps: number,
    readonly gustMps: number,
    readonly seed: number,
  ) {
    requireFinite('fromRad', fromRad);
    requireFinite('meanMps', meanMps);
    requireFinite('gustMps', gustMps);
    if (meanMps < 0) throw new ParameterError('speedMps', 'must be ≥ 0', meanMps);
    if (gustMps < 0) throw new ParameterError('gustMps', 'must be ≥ 0', gustMps);
    const rnd = mulberry32(seed);
    const lo = Math.log(GUST_PERIOD_MIN_S);
    const span = Math.log(GUST_PERIOD_MAX_S) - lo;
    for (let k = 0; k < GUST_COMPONENTS; k++) {
      const period = Math.exp(lo + span * ((k + rnd()) / GUST_COMPONENTS));
      this.omega[k] = (2 * Math.PI) / period;
      this.phase[k] = 2 * Math.PI * rnd();
    }
  }

  /** Wind speed at time t, m/s (never below 0). */
  speedAt(tS: number): number {
    if (this.gustMps === 0) return this.meanMps;
    let g = 0;
    for (let k = 0; k < GUST_COMPONENTS; k++) g += Math.sin(this.omega[k] * tS + this.phase[k]);
    return Math.max(0, this.meanMps + (this.gustMps * g) / GUST_COMPONENTS);
  }

  /** The air's velocity over ground at time t (blowing toward fromRad + π): out[0] north, out[1] east. */
  velocityAt(tS: number, out: Float64Array): void {
    const v = this.speedAt(tS);
    out[0] = -v * Math.cos(this.fromRad);
    out[1] = -v * Math.sin(this.fromRad);
  }
}
