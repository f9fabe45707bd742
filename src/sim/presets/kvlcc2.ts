/**
 * KVLCC2 (KRISO 300 000 dwt VLCC, the SIMMAN benchmark tanker) at full scale, for the MMG
 * standard method (../mmg.ts).
 *
 * Sources — every number below is tagged with one of them:
 *   [YY15-T1]  Yasukawa & Yoshimura (2015), J Mar Sci Technol 20:37–52, Table 1, principal
 *              particulars of KVLCC2, full scale (model L7 = 1/45.7 scale).
 *   [YY15-T2]  same paper, hydrodynamic force coefficients of KVLCC2 (non-dimensional, from
 *              captive model tests on the 7 m model; used unchanged at full scale here).
 *   [shipmmg]  ShipMMG/shipmmg (PyPI "shipmmg"), tests/test_mmg_3dof.py, KVLCC2_L7 fixture:
 *              same coefficients as [YY15-T2]; I_zG = m·(0.25·L)² and ρ = 1.025 t/m³.
 *   [open]     x′_P = −0.48, C_1 = 2.0, C_2 = 1.6 / 1.1: the wake-correction constants of [YY15-T2]
 *              as given in open implementations of the standard method that cite it (MarWaltz/
 *              TUD_RL's KVLCC2 class; another public KVLCC2 parameter file). shipmmg instead uses
 *              w_P = w_P0·exp(−4β_P²) with x′_P = −0.69 — a different (older) wake model.
 *   [MTS]      this project: the original MTS VLCC comparison (rudder rate 1.76 °/s, 15.5 kn).
 *
 * Known simplification: the coefficients are model-scale ones (no friction correction of R′_0 or
 * w_P0 for full-scale Reynolds number), so the solved full-scale revolutions differ from a real
 * ship's; the manoeuvring prediction is the one the standard method gives with model coefficients.
 */
import type { MmgParams } from '../models/mmg';

export const KVLCC2: MmgParams = {
  lengthM: 320.0, // [YY15-T1] L_pp
  breadthM: 58.0, // [YY15-T1] B
  draftM: 20.8, // [YY15-T1] d
  displacementM3: 312_600, // [YY15-T1] ∇
  xGM: 11.2, // [YY15-T1] x_G (forward of midship)
  kzzOverL: 0.25, // [shipmmg] I_zG = m (0.25 L)²
  rhoKgPerM3: 1025, // [shipmmg] ρ = 1.025 t/m³
  mxPrime: 0.022, // [YY15-T2] m′_x
  myPrime: 0.223, // [YY15-T2] m′_y
  jzPrime: 0.011, // [YY15-T2] J′_z
  r0Prime: 0.022, // [YY15-T2] R′_0
  xvvPrime: -0.04, // [YY15-T2] X′_vv
  xvrPrime: 0.002, // [YY15-T2] X′_vr
  xrrPrime: 0.011, // [YY15-T2] X′_rr
  xvvvvPrime: 0.771, // [YY15-T2] X′_vvvv
  yvPrime: -0.315, // [YY15-T2] Y′_v
  yrPrime: 0.083, // [YY15-T2] Y′_r
  yvvvPrime: -1.607, // [YY15-T2] Y′_vvv
  yvvrPrime: 0.379, // [YY15-T2] Y′_vvr
  yvrrPrime: -0.391, // [YY15-T2] Y′_vrr
  yrrrPrime: 0.008, // [YY15-T2] Y′_rrr
  nvPrime: -0.137, // [YY15-T2] N′_v
  nrPrime: -0.049, // [YY15-T2] N′_r
  nvvvPrime: -0.03, // [YY15-T2] N′_vvv
  nvvrPrime: -0.294, // [YY15-T2] N′_vvr
  nvrrPrime: 0.055, // [YY15-T2] N′_vrr
  nrrrPrime: -0.013, // [YY15-T2] N′_rrr
  propDiameterM: 9.86, // [YY15-T1] D_P
  tP: 0.22, // [YY15-T2] t_P
  wP0: 0.4, // [YY15-T2] w_P0
  xPPrime: -0.48, // [YY15-T2], [open] x′_P
  c1: 2.0, // [YY15-T2], [open] C_1
  c2Plus: 1.6, // [YY15-T2], [open] C_2 (β_P > 0)
  c2Minus: 1.1, // [YY15-T2], [open] C_2 (β_P < 0)
  kt0: 0.2931, // [YY15-T2] k_0
  kt1: -0.2753, // [YY15-T2] k_1
  kt2: -0.1385, // [YY15-T2] k_2
  rudderAreaM2: 112.5, // [YY15-T1] A_R
  rudderSpanM: 15.8, // [YY15-T1] H_R
  fAlpha: 2.747, // [YY15-T2] f_α
  epsilon: 1.09, // [YY15-T2] ε
  kappa: 0.5, // [YY15-T2] κ
  tR: 0.387, // [YY15-T2] t_R
  aH: 0.312, // [YY15-T2] a_H
  xHPrime: -0.464, // [YY15-T2] x′_H
  xRPrime: -0.5, // [YY15-T2] x′_R (standard value)
  gammaRPlus: 0.64, // [YY15-T2] γ_R (β_R > 0)
  gammaRMinus: 0.395, // [YY15-T2] γ_R (β_R < 0)
  lRPrime: -0.71, // [YY15-T2] l′_R
};

/**
 * KVLCC2 above-water geometry for Isherwood's wind loads (../wind.ts), full load at d = 20.8 m.
 * The KVLCC2 is a design (no ship was built), and none of the sources above gives its windage, so
 * these are estimates, each derived as stated:
 *   [SIMMAN]   SIMMAN 2008 workshop, KVLCC2 particulars: depth D = 30.0 m, L_oa ≈ 325 m
 *              (L_pp 320 m plus bow and stern overhang).
 *   [est-hull] hull above water: freeboard D − d = 9.2 m, over L_oa (lateral) and B (frontal).
 *   [est-dh]   a VLCC's aft deckhouse (accommodation + funnel) taken as 40 m long, 25 m high and
 *              40 m wide, its centre 30 m from the stern — typical of 300 000 dwt tankers' general
 *              arrangements; an assumption, not a measurement.
 */
export const KVLCC2_WINDAGE = {
  lengthOverallM: 325, // [SIMMAN]
  beamM: 58.0, // [YY15-T1]
  lateralAreaM2: 325 * 9.2 + 40 * 25, // [est-hull] + [est-dh] = 3990 m²
  frontalAreaM2: 58 * 9.2 + 40 * 25, // [est-hull] + [est-dh] = 1533.6 m²
  superstructureAreaM2: 40 * 25, // [est-dh]
  perimeterM: 2 * 325 + 2 * 9.2 + 2 * 25 + 2 * 40, // [est-hull] + [est-dh] outline ≈ 798 m
  // Centroid of hull strip (at 162.5 m) and deckhouse (325 − 30 = 295 m) weighted by area.
  centroidFromBowM: (325 * 9.2 * 162.5 + 40 * 25 * 295) / (325 * 9.2 + 40 * 25), // ≈ 195.7 m
  mastGroups: 1, // [est-dh] the foremast
} as const;
