/**
 * The MMG parameter record: every coefficient of the MMG standard method (Yasukawa & Yoshimura
 * 2015; equations in sim/models/mmg.ts), with units, the list of its keys for reading a scenario file's
 * `model.params`, and the checks a parameter set must pass before a model is built from it.
 */
import { ParameterError, requireFinite, requirePositive } from '../validation';

/** A complete MMG parameter set. Names are the scenario file's `model.params` keys. */
export interface MmgParams {
  // --- principal particulars ---
  /** Length between perpendiculars L_pp, m. */
  readonly lengthM: number;
  /** Breadth B, m. */
  readonly breadthM: number;
  /** Draught d, m. */
  readonly draftM: number;
  /** Displacement volume ∇, m³. */
  readonly displacementM3: number;
  /** Longitudinal centre of gravity x_G, m forward of midship. */
  readonly xGM: number;
  /** Yaw radius of gyration about G, as a fraction of L (–); I_zG = m (k_zz L)². */
  readonly kzzOverL: number;
  /** Water density ρ, kg/m³. */
  readonly rhoKgPerM3: number;
  // --- added masses (non-dimensional) ---
  /** Surge added mass m′_x = m_x / (½ρL²d) (–). */
  readonly mxPrime: number;
  /** Sway added mass m′_y = m_y / (½ρL²d) (–). */
  readonly myPrime: number;
  /** Yaw added moment of inertia J′_z = J_z / (½ρL⁴d) (–). */
  readonly jzPrime: number;
  // --- hull derivatives (non-dimensional) ---
  /** Straight-ahead resistance coefficient R′_0 (–). */
  readonly r0Prime: number;
  /** X′_vv (–). */
  readonly xvvPrime: number;
  /** X′_vr (–). */
  readonly xvrPrime: number;
  /** X′_rr (–). */
  readonly xrrPrime: number;
  /** X′_vvvv (–). */
  readonly xvvvvPrime: number;
  /** Y′_v (–). */
  readonly yvPrime: number;
  /** Y′_r (–). */
  readonly yrPrime: number;
  /** Y′_vvv (–). */
  readonly yvvvPrime: number;
  /** Y′_vvr (–). */
  readonly yvvrPrime: number;
  /** Y′_vrr (–). */
  readonly yvrrPrime: number;
  /** Y′_rrr (–). */
  readonly yrrrPrime: number;
  /** N′_v (–). */
  readonly nvPrime: number;
  /** N′_r (–). */
  readonly nrPrime: number;
  /** N′_vvv (–). */
  readonly nvvvPrime: number;
  /** N′_vvr (–). */
  readonly nvvrPrime: number;
  /** N′_vrr (–). */
  readonly nvrrPrime: number;
  /** N′_rrr (–). */
  readonly nrrrPrime: number;
  // --- propeller ---
  /** Propeller diameter D_P, m. */
  readonly propDiameterM: number;
  /** Thrust deduction factor t_P (–). */
  readonly tP: number;
  /** Wake fraction at the propeller in straight motion w_P0 (–). */
  readonly wP0: number;
  /** Effective longitudinal propeller position in β_P, x′_P = x_P/L (–). */
  readonly xPPrime: number;
  /** Wake correction constant C_1 (–). */
  readonly c1: number;
  /** Wake correction constant C_2 for β_P > 0 (–). */
  readonly c2Plus: number;
  /** Wake correction constant C_2 for β_P ≤ 0 (–). */
  readonly c2Minus: number;
  /** Open-water thrust coefficient K_T = k0 + k1 J + k2 J²: k0 (–). */
  readonly kt0: number;
  /** k1 (–). */
  readonly kt1: number;
  /** k2 (–). */
  readonly kt2: number;
  // --- rudder ---
  /** Rudder profile area A_R, m². */
  readonly rudderAreaM2: number;
  /** Rudder span H_R, m (η = D_P/H_R). */
  readonly rudderSpanM: number;
  /** Rudder lift gradient coefficient f_α (per rad, –). */
  readonly fAlpha: number;
  /** Ratio of wake fractions at rudder and propeller ε = (1 − w_R)/(1 − w_P) (–). */
  readonly epsilon: number;
  /** Propeller-slipstream constant κ for u_R (–). */
  readonly kappa: number;
  /** Steering resistance deduction factor t_R (–). */
  readonly tR: number;
  /** Rudder force increase factor a_H (–). */
  readonly aH: number;
  /** Position of the additional lateral force x′_H = x_H/L (–). */
  readonly xHPrime: number;
  /** Rudder position x′_R = x_R/L (–), −0.5 in the standard method. */
  readonly xRPrime: number;
  /** Flow-straightening coefficient γ_R for β_R > 0 (–). */
  readonly gammaRPlus: number;
  /** Flow-straightening coefficient γ_R for β_R ≤ 0 (–). */
  readonly gammaRMinus: number;
  /** Effective longitudinal rudder position in β_R, l′_R = l_R/L (–). */
  readonly lRPrime: number;
}

/** Every key of MmgParams, in declaration order (to validate a `params` record from a file). */
export const MMG_PARAM_KEYS = [
  'lengthM',
  'breadthM',
  'draftM',
  'displacementM3',
  'xGM',
  'kzzOverL',
  'rhoKgPerM3',
  'mxPrime',
  'myPrime',
  'jzPrime',
  'r0Prime',
  'xvvPrime',
  'xvrPrime',
  'xrrPrime',
  'xvvvvPrime',
  'yvPrime',
  'yrPrime',
  'yvvvPrime',
  'yvvrPrime',
  'yvrrPrime',
  'yrrrPrime',
  'nvPrime',
  'nrPrime',
  'nvvvPrime',
  'nvvrPrime',
  'nvrrPrime',
  'nrrrPrime',
  'propDiameterM',
  'tP',
  'wP0',
  'xPPrime',
  'c1',
  'c2Plus',
  'c2Minus',
  'kt0',
  'kt1',
  'kt2',
  'rudderAreaM2',
  'rudderSpanM',
  'fAlpha',
  'epsilon',
  'kappa',
  'tR',
  'aH',
  'xHPrime',
  'xRPrime',
  'gammaRPlus',
  'gammaRMinus',
  'lRPrime',
] as const satisfies readonly (keyof MmgParams)[];

const POSITIVE_KEYS: readonly (keyof MmgParams)[] = [
  'lengthM',
  'breadthM',
  'draftM',
  'displacementM3',
  'kzzOverL',
  'rhoKgPerM3',
  'propDiameterM',
  'rudderAreaM2',
  'rudderSpanM',
  'fAlpha',
  'epsilon',
  'kt0',
];

/** Throws ParameterError naming the first bad field. */
export function validateMmgParams(p: MmgParams): void {
  for (const k of MMG_PARAM_KEYS) requireFinite(k, p[k]);
  for (const k of POSITIVE_KEYS) requirePositive(k, p[k]);
  for (const k of ['mxPrime', 'myPrime', 'jzPrime'] as const)
    if (p[k] < 0) throw new ParameterError(k, 'must be ≥ 0', p[k]);
  for (const k of ['tP', 'wP0', 'tR'] as const)
    if (!(p[k] >= 0 && p[k] < 1)) throw new ParameterError(k, 'must be in [0, 1)', p[k]);
  if (p.propDiameterM > p.rudderSpanM)
    throw new ParameterError('propDiameterM', 'must be ≤ rudderSpanM (η = D_P/H_R ≤ 1)', p.propDiameterM);
}
