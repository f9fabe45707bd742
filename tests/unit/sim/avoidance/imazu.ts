/**
 * The 22 Imazu encounter situations (Imazu 1987), as set up by Sawada et al. (2021, J. Mar. Sci.
 * Technol.) for the KVLCC2: the own ship heads north (000°); one to three targets on the headings
 * below; every ship arrives at one point 25 min (1500 s) after the start. The overtaken ships
 * (target 1 in cases 3, 7, 15, 17, 20, 22) are slow.
 *
 * Geometry from the open-source TUD_RL implementation of that set-up (MarWaltz/TUD_RL,
 * tud_rl/envs/_envs/MMG_Imazu.py: "the 22 ship encounter situations of Imazu (1987) as detailed in
 * Sawada et al. (2021)"): target headings per case and the slow overtaken ship (propeller 0.7 rps
 * against 1.8 rps). The speeds here are ours: 15.5 kn (the KVLCC2's design speed) for all, 6 kn for
 * the slow ones (≈ 0.7/1.8 of it). In that source cases 5 and 8 have the same headings.
 */
import { knToMps } from '../../../../src/units/units';

export const IMAZU_MEET_S = 1500;
export const IMAZU_SPEED_MPS = knToMps(15.5);
export const IMAZU_SLOW_MPS = knToMps(6);

export interface ImazuCase {
  readonly n: number;
  /** Target headings, degrees true. */
  readonly headingsDeg: readonly number[];
  /** Target 1 is the slow ship being overtaken. */
  readonly slowFirst: boolean;
}

export const IMAZU_CASES: readonly ImazuCase[] = [
  { n: 1, headingsDeg: [180], slowFirst: false },
  { n: 2, headingsDeg: [270], slowFirst: false },
  { n: 3, headingsDeg: [0], slowFirst: true },
  { n: 4, headingsDeg: [45], slowFirst: false },
  { n: 5, headingsDeg: [180, 270], slowFirst: false },
  { n: 6, headingsDeg: [350, 315], slowFirst: false },
  { n: 7, headingsDeg: [0, 315], slowFirst: true },
  { n: 8, headingsDeg: [180, 270], slowFirst: false },
  { n: 9, headingsDeg: [330, 270], slowFirst: false },
  { n: 10, headingsDeg: [270, 15], slowFirst: false },
  { n: 11, headingsDeg: [90, 330], slowFirst: false },
  { n: 12, headingsDeg: [180, 315, 350], slowFirst: false },
  { n: 13, headingsDeg: [180, 10, 45], slowFirst: false },
  { n: 14, headingsDeg: [350, 315, 270], slowFirst: false },
  { n: 15, headingsDeg: [0, 315, 270], slowFirst: true },
  { n: 16, headingsDeg: [45, 90, 270], slowFirst: false },
  { n: 17, headingsDeg: [0, 10, 315], slowFirst: true },
  { n: 18, headingsDeg: [225, 345, 330], slowFirst: false },
  { n: 19, headingsDeg: [15, 345, 225], slowFirst: false },
  { n: 20, headingsDeg: [0, 345, 270], slowFirst: true },
  { n: 21, headingsDeg: [345, 15, 270], slowFirst: false },
  { n: 22, headingsDeg: [0, 315, 270], slowFirst: true },
];
