/**
 * The world's per-ship quantities as columns (one Float64Array per quantity, indexed by ship),
 * so the stepping kernels run flat loops over typed arrays instead of chasing one object per
 * ship. Capacity doubles as ships are added; `count` entries are live. SI units and radians.
 */
export class ShipColumns {
  count = 0;
  capacity = 0;
  latRad = new Float64Array(0);
  lngRad = new Float64Array(0);
  /** Actual rudder angle, rad. */
  rudderRad = new Float64Array(0);
  /** Rudder command in force, rad (clamped to ±max); any command source writes here. */
  commandRad = new Float64Array(0);
  rateRadPerS = new Float64Array(0);
  maxRad = new Float64Array(0);
  distanceRunM = new Float64Array(0);
  /** This step's north/east displacement, m (written by the integrators, read by the position pass). */
  stepNorthM = new Float64Array(0);
  stepEastM = new Float64Array(0);
  /** Time of the ship's next scheduled rudder command, s (Infinity when none is left). */
  nextCommandAtS = new Float64Array(0);
  /** Nomoto K (1/s), T (s) and U (m/s) of Nomoto ships (0 for other models), at the actual U. */
  kPerS = new Float64Array(0);
  tS = new Float64Array(0);
  speedMps = new Float64Array(0);
  /** Nomoto: commanded speed (engine order), m/s; K′, T′, L to recompute K, T; speed time constant, s. */
  speedCommandMps = new Float64Array(0);
  kPrime = new Float64Array(0);
  tPrime = new Float64Array(0);
  lengthM = new Float64Array(0);
  speedTauS = new Float64Array(0);
  /** Full Ahead speed (Nomoto, m/s) or revolutions (MMG, 1/s): what engine-order fractions scale. */
  fullAhead = new Float64Array(0);
  /** MMG: propeller revolutions in use and ordered, 1/s, and their rate limit, 1/s². */
  propRevPerS = new Float64Array(0);
  propRevCommand = new Float64Array(0);
  propRevRate = new Float64Array(0);
  /** Time of the ship's next scheduled engine order, s (Infinity when none is left). */
  nextEngineAtS = new Float64Array(0);
  /** Current over ground at the ship in the last step (north/east, m/s). */
  currentNorthMps = new Float64Array(0);
  currentEastMps = new Float64Array(0);

  /** Room for one more ship; returns its index. */
  add(): number {
    if (this.count === this.capacity) this.grow(Math.max(16, this.capacity * 2));
    return this.count++;
  }

  private grow(capacity: number): void {
    const more = (a: Float64Array) => {
      const b = new Float64Array(capacity);
      b.set(a);
      return b;
    };
    this.latRad = more(this.latRad);
    this.lngRad = more(this.lngRad);
    this.rudderRad = more(this.rudderRad);
    this.commandRad = more(this.commandRad);
    this.rateRadPerS = more(this.rateRadPerS);
    this.maxRad = more(this.maxRad);
    this.distanceRunM = more(this.distanceRunM);
    this.stepNorthM = more(this.stepNorthM);
    this.stepEastM = more(this.stepEastM);
    this.nextCommandAtS = more(this.nextCommandAtS);
    this.kPerS = more(this.kPerS);
    this.tS = more(this.tS);
    this.speedMps = more(this.speedMps);
    this.speedCommandMps = more(this.speedCommandMps);
    this.kPrime = more(this.kPrime);
    this.tPrime = more(this.tPrime);
    this.lengthM = more(this.lengthM);
    this.speedTauS = more(this.speedTauS);
    this.fullAhead = more(this.fullAhead);
    this.propRevPerS = more(this.propRevPerS);
    this.propRevCommand = more(this.propRevCommand);
    this.propRevRate = more(this.propRevRate);
    this.nextEngineAtS = more(this.nextEngineAtS);
    this.currentNorthMps = more(this.currentNorthMps);
    this.currentEastMps = more(this.currentEastMps);
    this.capacity = capacity;
  }
}

/** Every per-ship column of ShipColumns (what a checkpoint copies: sim/packed/). */
export const SHIP_COLUMN_NAMES = [
  'latRad',
  'lngRad',
  'rudderRad',
  'commandRad',
  'rateRadPerS',
  'maxRad',
  'distanceRunM',
  'stepNorthM',
  'stepEastM',
  'nextCommandAtS',
  'kPerS',
  'tS',
  'speedMps',
  'speedCommandMps',
  'kPrime',
  'tPrime',
  'lengthM',
  'speedTauS',
  'fullAhead',
  'propRevPerS',
  'propRevCommand',
  'propRevRate',
  'nextEngineAtS',
  'currentNorthMps',
  'currentEastMps',
] as const satisfies readonly (keyof ShipColumns)[];

export type ShipColumnName = (typeof SHIP_COLUMN_NAMES)[number];
