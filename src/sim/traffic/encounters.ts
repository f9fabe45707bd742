/**
 * Encounters, collisions and groundings — the traffic monitor (pure; reads the World through its
 * public API only).
 *
 * API for the CLI and the page:
 *   const mon = new EncounterMonitor({ cpaAlarmM: 1852, tcpaAlarmS: 720 }, { land });
 *   mon.update(world)      → the events new at this instant (also appended to mon.log)
 *   mon.afterStep(world)   → the same, but only on the check cadence (every `checkEveryS` of
 *                            simulated time, default 1 s; [] otherwise): call it after each step
 *   mon.check(kin, tS)     → the same on ShipKinematics filled by hand (tests, benches, a worker)
 *   mon.pairs()            → every pair within the search range at the last check, as typed arrays
 *                            (i < j, CPA m, TCPA s, range m): ARPA-style target data
 *   mon.nearestCpaM[i], nearestTcpaS[i], nearestOther[i]
 *                          → per ship, the approaching pair (TCPA > 0) with the smallest CPA at the
 *                            last check (NaN / −1 when none): the traffic table's CPA/TCPA columns
 *   mon.log                → every event so far, in order
 * One monitor per world: pair and ship state is kept by ship index, so when ships are removed (the
 * indices shift) start a new monitor. Ships added at the end are picked up at the next check.
 *
 * Events (`TrafficEvent`, DESIGN.md "Events CSV"): t_s, event, ship, other, cpa_m, tcpa_s, lat/lng.
 *   - cpa_alarm: the pair's CPA first falls below cpaAlarmM with 0 < TCPA ≤ tcpaAlarmS. Once per
 *     pair until it clears: CPA ≥ CLEAR_FACTOR·cpaAlarmM, or TCPA > CLEAR_FACTOR·tcpaAlarmS, or
 *     TCPA < −PASSED_FRACTION·tcpaAlarmS (well past the CPA, opening), or the pair leaves the
 *     search range. The 10 % bands keep an alarm from firing again and again while a value hovers
 *     at its threshold. Classified by COLREG (colregs.ts) from `ship`'s point of view.
 *   - collision: the two hull outlines (hullShape.ts, as the map draws them) overlap; once per
 *     pair until they no longer overlap.
 *   - grounding: a hull outline meets land (landIndex.ts; only with a land index); once per ship
 *     until the hull is clear of land again.
 *   `ship` is the own ship of a pair with exactly one own ship (role "own"); otherwise (two own
 *   ships, or two traffic ships) the lower index — traffic–traffic pairs are monitored and
 *   classified the same way, from the lower-index ship's point of view (COLREG binds every vessel;
 *   the other ship's class is the mirror: give-way ↔ stand-on, overtaking ↔ overtaken).
 *   lat/lng: where `ship` is at t_s. Within one check, events are ordered by kind (cpa_alarm,
 *   collision, grounding), then ship, then other: the same run gives the same log.
 *
 * Rate: checks run every `checkEveryS` (default 1 s) of simulated time, on whole steps, so the
 * log does not depend on frame rate or time acceleration. CPA/TCPA change slowly (an ARPA updates
 * every few seconds); a collision or grounding is seen at most one interval after the first
 * contact (at 30 kn closing, ≤ 15 m of overlap), which keeps 5 000 ships cheap at every step.
 *
 * Search range: a pair can only alarm (or stay alarmed) if it is closer than
 *     R = CLEAR_FACTOR · (cpaAlarmM + 2·Umax·tcpaAlarmS),
 * since CPA ≤ c and TCPA ≤ t imply range ≤ c + |v_rel|·t and |v_rel| ≤ 2·Umax (Umax: the fastest
 * ship's speed over ground at this check). R is at least twice the largest hull radius (for the
 * collision check). With 1 NM, 12 min and 15 kn ships: R = 1.1·(1852 + 2·7.72·720) ≈ 14.3 km.
 * The pairs within R come from a 3-D spatial hash grid of cell R (pairGrid.ts), not all N² pairs.
 */
import { EARTH_RADIUS_M } from '../../geo/spherical';
import type { World } from '../world/world';
import { requirePositive, ParameterError } from '../validation';
import { radToDeg } from '../../units/units';
import { classifyEncounter, type EncounterClass } from './colregs';
import { cpaTcpa, relativeNE } from './cpa';
import { hullRadiusM, hullsOverlap } from './collision';
import { hullMeetsLand } from './grounding';
import { ShipKinematics } from './kinematics';
import type { LandIndex } from './landIndex';
import { PairGrid } from './pairGrid';
import { PairSet } from './pairSet';

export interface EncounterSettings {
  /** Alarm when the predicted CPA is below this, m (default 1852 = 1 NM). */
  readonly cpaAlarmM: number;
  /** … and 0 < TCPA ≤ this, s (default 720 = 12 min). */
  readonly tcpaAlarmS: number;
  /** Simulated time between checks, s (default 1; a whole number of steps). */
  readonly checkEveryS?: number;
}

export const DEFAULT_ENCOUNTERS: Required<EncounterSettings> = {
  cpaAlarmM: 1852,
  tcpaAlarmS: 720,
  checkEveryS: 1,
};
/** An alarm clears only 10 % beyond its thresholds (hysteresis). */
export const CLEAR_FACTOR = 1.1;
/** … or once TCPA < −this·tcpaAlarmS (the ships have passed and are opening). */
export const PASSED_FRACTION = 0.1;

export type TrafficEventKind = 'cpa_alarm' | 'collision' | 'grounding';
const KIND_ORDER: Record<TrafficEventKind, number> = { cpa_alarm: 0, collision: 1, grounding: 2 };

export interface TrafficEvent {
  /** Simulated time, s. */
  readonly tS: number;
  readonly kind: TrafficEventKind;
  /** Ship index (the own ship of a mixed pair). */
  readonly ship: number;
  /** The other ship's index; null for a grounding. */
  readonly other: number | null;
  /** Predicted CPA (m) and TCPA (s) — cpa_alarm only, else null. */
  readonly cpaM: number | null;
  readonly tcpaS: number | null;
  /** Where `ship` is at tS. */
  readonly latDeg: number;
  readonly lngDeg: number;
  /** COLREG class from `ship`'s point of view — cpa_alarm only. */
  readonly encounter?: EncounterClass;
}

/** Every pair within the search range at the last check (the first `count` entries are valid). */
export interface PairTable {
  readonly count: number;
  readonly i: Int32Array;
  readonly j: Int32Array;
  readonly cpaM: Float64Array;
  readonly tcpaS: Float64Array;
  readonly rangeM: Float64Array;
}

/** Collision pair keys i·2¹⁵ + j stay small integers (fast Map keys in V8) up to MAX_SHIPS ships. */
const PAIR_KEY = 32768;
export const MAX_SHIPS = PAIR_KEY;

export class EncounterMonitor {
  readonly settings: Required<EncounterSettings>;
  readonly log: TrafficEvent[] = [];
  /** Search range of the last check, m. */
  rangeM = 0;
  nearestCpaM = new Float64Array(0);
  nearestTcpaS = new Float64Array(0);
  nearestOther = new Int32Array(0);

  private land: LandIndex | null;
  /** Keep the pairs() table (off where nothing reads it: the page's worker). */
  private readonly recordPairs: boolean;
  private readonly kin = new ShipKinematics();
  private readonly grid = new PairGrid();
  private pairI = new Int32Array(64);
  private pairJ = new Int32Array(64);
  private pairCpa = new Float64Array(64);
  private pairTcpa = new Float64Array(64);
  private pairRange = new Float64Array(64);
  private pairCount = 0;
  /** Active alarms (pair → the check at which it last held) and collisions (pair key → same). */
  private readonly alarms = new PairSet();
  private readonly collisions = new Map<number, number>();
  private grounded = new Uint8Array(0);
  /** Per ship: hull bounding radius, m. */
  private radius = new Float64Array(0);
  private generation = 0;
  private tS = 0;
  private current: ShipKinematics = this.kin;
  private readonly fresh: TrafficEvent[] = [];
  private readonly rel = new Float64Array(2);
  private readonly cpa = new Float64Array(2);
  private readonly visitPair = (i: number, j: number) => this.onPair(i, j);

  constructor(
    settings: Partial<EncounterSettings> = {},
    options: { land?: LandIndex | null; recordPairs?: boolean } = {},
  ) {
    const s = { ...DEFAULT_ENCOUNTERS, ...settings };
    requirePositive('cpaAlarmM', s.cpaAlarmM);
    requirePositive('tcpaAlarmS', s.tcpaAlarmS);
    requirePositive('checkEveryS', s.checkEveryS);
    this.settings = s;
    this.land = options.land ?? null;
    this.recordPairs = options.recordPairs ?? true;
  }

  /**
   * Grounding checks from the next check on (the page's land index arrives after the run may have
   * started); ships already on land then report a grounding at that check.
   */
  setLand(land: LandIndex | null): void {
    this.land = land;
  }

  /** Whole steps between checks; throws if checkEveryS is not a multiple of dtS. */
  stepsPerCheck(dtS: number): number {
    const n = Math.round(this.settings.checkEveryS / dtS);
    if (n < 1 || Math.abs(n * dtS - this.settings.checkEveryS) > 1e-9 * this.settings.checkEveryS)
      throw new ParameterError(
        'checkEveryS',
        `must be a whole number of steps of ${dtS} s`,
        this.settings.checkEveryS,
      );
    return n;
  }

  /** Checks when the world is on the check cadence (call after every step); else returns []. */
  afterStep(world: World): readonly TrafficEvent[] {
    if (world.stepCount % this.stepsPerCheck(world.dtS) !== 0) return [];
    return this.update(world);
  }

  /** Checks the world now; returns the new events (also appended to `log`). */
  update(world: World): readonly TrafficEvent[] {
    this.kin.readWorld(world);
    return this.check(this.kin, world.tS);
  }

  pairs(): PairTable {
    return {
      count: this.pairCount,
      i: this.pairI,
      j: this.pairJ,
      cpaM: this.pairCpa,
      tcpaS: this.pairTcpa,
      rangeM: this.pairRange,
    };
  }

  /** One check of the ships in `kin` at time tS; returns the new events (also appended to `log`). */
  check(kin: ShipKinematics, tS: number): TrafficEvent[] {
    const n = kin.count;
    if (n > MAX_SHIPS)
      throw new RangeError(`the encounter monitor handles up to ${MAX_SHIPS} ships (got ${n})`);
    this.current = kin;
    this.tS = tS;
    this.generation++;
    this.fresh.length = 0;
    this.pairCount = 0;
    this.resizePerShip(n);
    this.alarms.ensureShips(n);
    this.nearestCpaM.fill(NaN, 0, n);
    this.nearestTcpaS.fill(NaN, 0, n);
    this.nearestOther.fill(-1, 0, n);
    let uMax = 0;
    let rMax = 0;
    for (let i = 0; i < n; i++) {
      const u2 = kin.vNorth[i] * kin.vNorth[i] + kin.vEast[i] * kin.vEast[i];
      if (u2 > uMax) uMax = u2;
      const r = hullRadiusM(kin.lengthM[i], kin.breadthM[i]);
      this.radius[i] = r;
      if (r > rMax) rMax = r;
    }
    uMax = Math.sqrt(uMax);
    const { cpaAlarmM, tcpaAlarmS } = this.settings;
    this.rangeM = Math.max(CLEAR_FACTOR * (cpaAlarmM + 2 * uMax * tcpaAlarmS), 2 * rMax);
    if (n > 1) {
      this.grid.build(n, kin.latRad, kin.lngRad, this.rangeM);
      this.grid.forEachPair(this.visitPair);
    }
    const gen = this.generation;
    this.alarms.sweep(n, gen);
    for (const [key, seen] of this.collisions) if (seen !== gen) this.collisions.delete(key);
    if (this.land) this.checkGroundings(kin);
    this.fresh.sort(
      (a, b) =>
        KIND_ORDER[a.kind] - KIND_ORDER[b.kind] || a.ship - b.ship || (a.other ?? -1) - (b.other ?? -1),
    );
    for (const e of this.fresh) this.log.push(e);
    return this.fresh.slice();
  }

  private onPair(i: number, j: number): void {
    const k = this.current;
    const rel = this.rel;
    relativeNE(k.latRad[i], k.lngRad[i], k.latRad[j], k.lngRad[j], rel);
    const pN = rel[0];
    const pE = rel[1];
    cpaTcpa(pN, pE, k.vNorth[j] - k.vNorth[i], k.vEast[j] - k.vEast[i], this.cpa);
    const cpaM = this.cpa[0];
    const tcpaS = this.cpa[1];
    const rangeM = Math.sqrt(pN * pN + pE * pE);
    if (this.recordPairs) this.recordPair(i, j, cpaM, tcpaS, rangeM);
    if (tcpaS > 0) {
      if (!(cpaM >= this.nearestCpaM[i])) this.setNearest(i, j, cpaM, tcpaS);
      if (!(cpaM >= this.nearestCpaM[j])) this.setNearest(j, i, cpaM, tcpaS);
    }
    const { cpaAlarmM, tcpaAlarmS } = this.settings;
    // the pair as reported: the own ship first when exactly one is own
    const swap = k.own[j] === 1 && k.own[i] === 0;
    const ship = swap ? j : i;
    const other = swap ? i : j;
    const trigger = cpaM < cpaAlarmM && tcpaS > 0 && tcpaS <= tcpaAlarmS;
    const active = this.alarms.find(i, j);
    if (active >= 0) {
      const holds =
        cpaM < CLEAR_FACTOR * cpaAlarmM &&
        tcpaS <= CLEAR_FACTOR * tcpaAlarmS &&
        tcpaS >= -PASSED_FRACTION * tcpaAlarmS;
      if (holds) this.alarms.touch(active, this.generation);
      else this.alarms.remove(i, j);
    } else if (trigger) {
      this.alarms.add(i, j, this.generation);
      const sN = swap ? -pN : pN;
      const sE = swap ? -pE : pE;
      this.fresh.push({
        tS: this.tS,
        kind: 'cpa_alarm',
        ship,
        other,
        cpaM,
        tcpaS,
        latDeg: radToDeg(k.latRad[ship]),
        lngDeg: radToDeg(k.lngRad[ship]),
        encounter: classifyEncounter(sN, sE, k.headingRad[ship], k.headingRad[other]),
      });
    }
    // collision: only when the bounding circles meet
    if (rangeM <= this.radius[i] + this.radius[j]) {
      const key = i * PAIR_KEY + j;
      const hit = hullsOverlap(
        k.headingRad[i],
        k.lengthM[i],
        k.breadthM[i],
        pN,
        pE,
        k.headingRad[j],
        k.lengthM[j],
        k.breadthM[j],
      );
      if (hit) {
        if (!this.collisions.has(key)) {
          this.fresh.push({
            tS: this.tS,
            kind: 'collision',
            ship,
            other,
            cpaM: null,
            tcpaS: null,
            latDeg: radToDeg(k.latRad[ship]),
            lngDeg: radToDeg(k.lngRad[ship]),
          });
        }
        this.collisions.set(key, this.generation);
      }
    }
  }

  private checkGroundings(k: ShipKinematics): void {
    const land = this.land as LandIndex;
    for (let i = 0; i < k.count; i++) {
      const lat = k.latRad[i];
      const lng = k.lngRad[i];
      const aground = hullMeetsLand(land, lat, lng, k.headingRad[i], k.lengthM[i], k.breadthM[i]);
      if (aground && this.grounded[i] === 0) {
        this.fresh.push({
          tS: this.tS,
          kind: 'grounding',
          ship: i,
          other: null,
          cpaM: null,
          tcpaS: null,
          latDeg: radToDeg(lat),
          lngDeg: radToDeg(lng),
        });
      }
      this.grounded[i] = aground ? 1 : 0;
    }
  }

  private setNearest(i: number, other: number, cpaM: number, tcpaS: number): void {
    this.nearestCpaM[i] = cpaM;
    this.nearestTcpaS[i] = tcpaS;
    this.nearestOther[i] = other;
  }

  private recordPair(i: number, j: number, cpaM: number, tcpaS: number, rangeM: number): void {
    const c = this.pairCount;
    if (c === this.pairI.length) {
      const cap = 2 * c;
      const gi = new Int32Array(cap);
      gi.set(this.pairI);
      this.pairI = gi;
      const gj = new Int32Array(cap);
      gj.set(this.pairJ);
      this.pairJ = gj;
      const grow = (a: Float64Array) => {
        const b = new Float64Array(cap);
        b.set(a);
        return b;
      };
      this.pairCpa = grow(this.pairCpa);
      this.pairTcpa = grow(this.pairTcpa);
      this.pairRange = grow(this.pairRange);
    }
    this.pairI[c] = i;
    this.pairJ[c] = j;
    this.pairCpa[c] = cpaM;
    this.pairTcpa[c] = tcpaS;
    this.pairRange[c] = rangeM;
    this.pairCount = c + 1;
  }

  private resizePerShip(n: number): void {
    if (n > this.nearestCpaM.length) {
      const cap = Math.max(n, 2 * this.nearestCpaM.length);
      this.nearestCpaM = new Float64Array(cap);
      this.nearestTcpaS = new Float64Array(cap);
      this.nearestOther = new Int32Array(cap);
      const g = new Uint8Array(cap);
      g.set(this.grounded);
      this.grounded = g;
      this.radius = new Float64Array(cap);
    }
  }
}

/** Brute force over all N² pairs within `rangeM` (chord), for tests: the grid must give the same set. */
export function pairsBruteForce(kin: ShipKinematics, rangeM: number): [number, number][] {
  const out: [number, number][] = [];
  const r2 = (rangeM / EARTH_RADIUS_M) ** 2;
  for (let i = 0; i < kin.count; i++)
    for (let j = i + 1; j < kin.count; j++) {
      const a = kin.latRad[i];
      const b = kin.latRad[j];
      const dx = Math.cos(b) * Math.cos(kin.lngRad[j]) - Math.cos(a) * Math.cos(kin.lngRad[i]);
      const dy = Math.cos(b) * Math.sin(kin.lngRad[j]) - Math.cos(a) * Math.sin(kin.lngRad[i]);
      const dz = Math.sin(b) - Math.sin(a);
      if (dx * dx + dy * dy + dz * dz <= r2) out.push([i, j]);
    }
  return out;
}
