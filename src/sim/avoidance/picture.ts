/**
 * What the own ship's lookout sees at one check: her own position and velocity over ground, and
 * each candidate target's position relative to her (local north/east plane) and velocity over
 * ground — the radar/AIS picture, nothing a watchkeeper could not know. Structure of arrays,
 * grown once and reused: no allocation per ship per check.
 */
import { relativeNE } from '../traffic/cpa';
import type { ShipKinematics } from '../traffic/kinematics';

export class LookoutPicture {
  ownLatRad = 0;
  ownLngRad = 0;
  ownVNorth = 0;
  ownVEast = 0;
  ownHeadingRad = 0;
  count = 0;
  /** The target's ship index in the world (what events name as `other`). */
  ship = new Int32Array(0);
  /** Target position relative to the own ship, m (north, east). */
  relNorth = new Float64Array(0);
  relEast = new Float64Array(0);
  /** Target velocity over ground, m/s. */
  vNorth = new Float64Array(0);
  vEast = new Float64Array(0);
  /** Target heading, rad (stands in for her course when she is stopped). */
  headingRad = new Float64Array(0);

  private readonly ne = new Float64Array(2);

  setOwn(latRad: number, lngRad: number, vNorth: number, vEast: number, headingRad: number): void {
    this.ownLatRad = latRad;
    this.ownLngRad = lngRad;
    this.ownVNorth = vNorth;
    this.ownVEast = vEast;
    this.ownHeadingRad = headingRad;
    this.count = 0;
  }

  addTarget(
    ship: number,
    relNorth: number,
    relEast: number,
    vNorth: number,
    vEast: number,
    headingRad: number,
  ): void {
    const k = this.count;
    if (k === this.ship.length) this.grow(Math.max(8, 2 * k));
    this.ship[k] = ship;
    this.relNorth[k] = relNorth;
    this.relEast[k] = relEast;
    this.vNorth[k] = vNorth;
    this.vEast[k] = vEast;
    this.headingRad[k] = headingRad;
    this.count = k + 1;
  }

  /**
   * Ship `own` and the candidate targets `targets[0 … targetCount)` (e.g. her neighbours from the
   * encounter monitor's PairGrid) from the kinematics columns; `own` itself is skipped if listed.
   */
  fill(own: number, ships: ShipKinematics, targets: Int32Array, targetCount: number): void {
    this.setOwn(
      ships.latRad[own],
      ships.lngRad[own],
      ships.vNorth[own],
      ships.vEast[own],
      ships.headingRad[own],
    );
    for (let m = 0; m < targetCount; m++) {
      const j = targets[m];
      if (j === own) continue;
      relativeNE(ships.latRad[own], ships.lngRad[own], ships.latRad[j], ships.lngRad[j], this.ne);
      this.addTarget(j, this.ne[0], this.ne[1], ships.vNorth[j], ships.vEast[j], ships.headingRad[j]);
    }
  }

  /** Index of ship `ship` among the targets, or −1. */
  indexOf(ship: number): number {
    for (let k = 0; k < this.count; k++) if (this.ship[k] === ship) return k;
    return -1;
  }

  private grow(cap: number): void {
    const f = (a: Float64Array) => {
      const b = new Float64Array(cap);
      b.set(a);
      return b;
    };
    const s = new Int32Array(cap);
    s.set(this.ship);
    this.ship = s;
    this.relNorth = f(this.relNorth);
    this.relEast = f(this.relEast);
    this.vNorth = f(this.vNorth);
    this.vEast = f(this.vEast);
    this.headingRad = f(this.headingRad);
  }
}
