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
import { degToRad, knToMps } from '../../../../src/units/units';

export const IMAZU_MEET_S = 1500;
export const IMAZU_SPEED_MPS = knToMps(15.5);
export const IMAZU_SLOW_MPS = knToMps(6);

/** Rules 13–15 from the own ship's side, per target (what the geometry makes each encounter). */
export type ImazuSituation = 'head-on' | 'crossing-give-way' | 'crossing-stand-on' | 'overtaking';

export interface ImazuCase {
  readonly n: number;
  /** Target headings, degrees true. */
  readonly headingsDeg: readonly number[];
  /** Target 1 is the slow ship being overtaken. */
  readonly slowFirst: boolean;
  readonly situations: readonly ImazuSituation[];
}

export const IMAZU_CASES: readonly ImazuCase[] = [
  { n: 1, headingsDeg: [180], slowFirst: false, situations: ['head-on'] },
  { n: 2, headingsDeg: [270], slowFirst: false, situations: ['crossing-give-way'] },
  { n: 3, headingsDeg: [0], slowFirst: true, situations: ['overtaking'] },
  { n: 4, headingsDeg: [45], slowFirst: false, situations: ['crossing-stand-on'] },
  { n: 5, headingsDeg: [180, 270], slowFirst: false, situations: ['head-on', 'crossing-give-way'] },
  { n: 6, headingsDeg: [350, 315], slowFirst: false, situations: ['crossing-give-way', 'crossing-give-way'] },
  { n: 7, headingsDeg: [0, 315], slowFirst: true, situations: ['overtaking', 'crossing-give-way'] },
  { n: 8, headingsDeg: [180, 270], slowFirst: false, situations: ['head-on', 'crossing-give-way'] },
  { n: 9, headingsDeg: [330, 270], slowFirst: false, situations: ['crossing-give-way', 'crossing-give-way'] },
  { n: 10, headingsDeg: [270, 15], slowFirst: false, situations: ['crossing-give-way', 'crossing-stand-on'] },
  { n: 11, headingsDeg: [90, 330], slowFirst: false, situations: ['crossing-stand-on', 'crossing-give-way'] },
  {
    n: 12,
    headingsDeg: [180, 315, 350],
    slowFirst: false,
    situations: ['head-on', 'crossing-give-way', 'crossing-give-way'],
  },
  {
    n: 13,
    headingsDeg: [180, 10, 45],
    slowFirst: false,
    situations: ['head-on', 'crossing-stand-on', 'crossing-stand-on'],
  },
  {
    n: 14,
    headingsDeg: [350, 315, 270],
    slowFirst: false,
    situations: ['crossing-give-way', 'crossing-give-way', 'crossing-give-way'],
  },
  {
    n: 15,
    headingsDeg: [0, 315, 270],
    slowFirst: true,
    situations: ['overtaking', 'crossing-give-way', 'crossing-give-way'],
  },
  {
    n: 16,
    headingsDeg: [45, 90, 270],
    slowFirst: false,
    situations: ['crossing-stand-on', 'crossing-stand-on', 'crossing-give-way'],
  },
  {
    n: 17,
    headingsDeg: [0, 10, 315],
    slowFirst: true,
    situations: ['overtaking', 'crossing-stand-on', 'crossing-give-way'],
  },
  {
    n: 18,
    headingsDeg: [225, 345, 330],
    slowFirst: false,
    situations: ['crossing-give-way', 'crossing-give-way', 'crossing-give-way'],
  },
  {
    n: 19,
    headingsDeg: [15, 345, 225],
    slowFirst: false,
    situations: ['crossing-stand-on', 'crossing-give-way', 'crossing-give-way'],
  },
  {
    n: 20,
    headingsDeg: [0, 345, 270],
    slowFirst: true,
    situations: ['overtaking', 'crossing-give-way', 'crossing-give-way'],
  },
  {
    n: 21,
    headingsDeg: [345, 15, 270],
    slowFirst: false,
    situations: ['crossing-give-way', 'crossing-stand-on', 'crossing-give-way'],
  },
  {
    n: 22,
    headingsDeg: [0, 315, 270],
    slowFirst: true,
    situations: ['overtaking', 'crossing-give-way', 'crossing-give-way'],
  },
];

/** The own ship (index 0) and the targets of a case, `tS` seconds after the start, on a flat sea (north/east metres, meeting point at the origin). */
export function imazuShips(
  c: ImazuCase,
  tS: number,
): { n: number; e: number; courseRad: number; speedMps: number }[] {
  const left = IMAZU_MEET_S - tS;
  const ships = [{ n: -IMAZU_SPEED_MPS * left, e: 0, courseRad: 0, speedMps: IMAZU_SPEED_MPS }];
  c.headingsDeg.forEach((h, k) => {
    const u = k === 0 && c.slowFirst ? IMAZU_SLOW_MPS : IMAZU_SPEED_MPS;
    const r = degToRad(h);
    ships.push({ n: -u * Math.cos(r) * left, e: -u * Math.sin(r) * left, courseRad: r, speedMps: u });
  });
  return ships;
}
