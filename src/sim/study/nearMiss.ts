/**
 * Near misses: a pair of ships whose actual centre-to-centre separation falls below a threshold d
 * counts once per encounter, and counts again only after the pair has opened past REARM_FACTOR·d
 * (so a pair hovering at d is one near miss, not one per check). Several thresholds at once, each
 * with its own encounters. Pure; fed the same ShipKinematics the encounter monitor checks.
 *
 * Separation is the local north/east distance the encounter monitor uses (cpa.ts relativeNE). The
 * pairs come from the monitor's spatial hash grid (pairGrid.ts) with a range a little beyond
 * REARM_FACTOR × the largest threshold: a pair the grid does not visit is farther apart than that,
 * so it is re-armed for every threshold. Cost per check: O(N + pairs within range).
 */
import { relativeNE } from '../traffic/cpa';
import type { ShipKinematics } from '../traffic/kinematics';
import { PairGrid } from '../traffic/pairGrid';
import { PairSet } from '../traffic/pairSet';
import { requirePositive } from '../validation';

/** A counted pair re-arms once it opens past this × the threshold. */
export const REARM_FACTOR = 1.5;
/** The grid's range over REARM_FACTOR·d: the grid's chord and relativeNE's distance differ a little. */
const RANGE_MARGIN = 1.02;

export interface NearMiss {
  /** Simulated time of the check that saw it, s. */
  readonly tS: number;
  /** Index into the thresholds. */
  readonly threshold: number;
  /** The pair, i < j. */
  readonly i: number;
  readonly j: number;
  readonly separationM: number;
  /** Where ship i is (the pair's lower index), rad. */
  readonly latRad: number;
  readonly lngRad: number;
}

export class NearMissCounter {
  readonly thresholdsM: readonly number[];
  /** Near misses so far per threshold. */
  readonly counts: number[];
  private readonly counted: PairSet[];
  private readonly grid = new PairGrid();
  private readonly rel = new Float64Array(2);
  private readonly rangeM: number;
  private generation = 0;
  private kin: ShipKinematics | null = null;
  private tS = 0;
  private fresh: NearMiss[] = [];
  private readonly visit = (i: number, j: number) => this.onPair(i, j);

  constructor(thresholdsM: readonly number[]) {
    if (thresholdsM.length === 0) throw new RangeError('give at least one near-miss threshold');
    thresholdsM.forEach((d) => requirePositive('nearMissM', d));
    this.thresholdsM = [...thresholdsM];
    this.counts = thresholdsM.map(() => 0);
    this.counted = thresholdsM.map(() => new PairSet());
    this.rangeM = RANGE_MARGIN * REARM_FACTOR * Math.max(...thresholdsM);
  }

  /** One check of the ships in `kin` at tS; returns the near misses new at it, by threshold then pair. */
  check(kin: ShipKinematics, tS: number): NearMiss[] {
    const n = kin.count;
    this.kin = kin;
    this.tS = tS;
    this.generation++;
    this.fresh = [];
    for (const set of this.counted) set.ensureShips(n);
    if (n > 1) {
      this.grid.build(n, kin.latRad, kin.lngRad, this.rangeM);
      this.grid.forEachPair(this.visit);
    }
    for (const set of this.counted) set.sweep(n, this.generation);
    this.fresh.sort((a, b) => a.threshold - b.threshold || a.i - b.i || a.j - b.j);
    return this.fresh;
  }

  private onPair(i: number, j: number): void {
    const k = this.kin!;
    relativeNE(k.latRad[i], k.lngRad[i], k.latRad[j], k.lngRad[j], this.rel);
    const sep = Math.hypot(this.rel[0], this.rel[1]);
    for (let t = 0; t < this.thresholdsM.length; t++) {
      const d = this.thresholdsM[t];
      const set = this.counted[t];
      const r = set.find(i, j);
      if (r >= 0) {
        if (sep <= REARM_FACTOR * d) set.touch(r, this.generation);
        else set.remove(i, j);
      } else if (sep < d) {
        set.add(i, j, this.generation);
        this.counts[t]++;
        this.fresh.push({
          tS: this.tS,
          threshold: t,
          i,
          j,
          separationM: sep,
          latRad: k.latRad[i],
          lngRad: k.lngRad[i],
        });
      }
    }
  }
}

/**
 * The same count by brute force over every pair and every sample (tests): `sepM(s, i, j)` is the
 * separation at sample s. Returns the count per threshold.
 */
export function countNearMissesBruteForce(
  samples: number,
  ships: number,
  sepM: (s: number, i: number, j: number) => number,
  thresholdsM: readonly number[],
): number[] {
  return thresholdsM.map((d) => {
    let count = 0;
    for (let i = 0; i < ships; i++)
      for (let j = i + 1; j < ships; j++) {
        let armed = true;
        for (let s = 0; s < samples; s++) {
          const sep = sepM(s, i, j);
          if (armed && sep < d) {
            count++;
            armed = false;
          } else if (!armed && sep > REARM_FACTOR * d) armed = true;
        }
      }
    return count;
  });
}
