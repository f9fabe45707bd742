/**
 * A "recorded" ship: one that replays a recorded track (AIS reports) instead of answering a
 * rudder. It is an ordinary ShipModel, so the World, its snapshot, the traffic table, CPA/TCPA,
 * the map and the NMEA/AIS output treat it like any other ship (role "traffic").
 *
 * How it follows the track: its state carries its own clock (entry 4, dt/dt = 1), so every RK4
 * stage knows the time; between two fixes the ship moves at the constant north/east velocity of
 * the rhumb line from one fix to the next (the World moves ships on the sphere in small steps at
 * constant bearing — a rhumb line — so it arrives at the next fix; the only error is at a fix
 * inside a step, ≤ |Δv|·dt), its heading turns at the constant rate from one reported heading to
 * the next (the short way), and its rate of turn follows that rate with a ROT_LAG_S lag (shown in
 * the readouts and sent as AIS ROT). Before its first fix it waits there; after its last fix it
 * stops there. A current, if any, is taken out (the track is already over the ground).
 *
 * RK4 evaluates the last stage of a step that ends on a fix with the NEXT leg's velocity, an error
 * of ≤ |Δv|·dt/6 at each fix; so the motion is also pulled toward the nominal track position and
 * heading with a HOLD_S time constant, and such errors decay instead of adding up over a long track.
 */
import { EARTH_RADIUS_M } from '../../geo/spherical';
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R, type ShipModel } from '../ship';

/** Lag of the shown rate of turn behind the track's turning rate, s. */
export const ROT_LAG_S = 2;
/** Time constant of the pull back onto the nominal track (position and heading), s. */
export const HOLD_S = 1;
const IDX_T = 4;

export interface TrackFix {
  readonly tS: number;
  readonly latRad: number;
  readonly lngRad: number;
  /** Heading, rad (NaN when the report had none: then course over ground, then the track). */
  readonly headingRad: number;
}

const wrapPi = (a: number): number => a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));

/** Rhumb line from a to b: north and east distance, m (east the short way round the globe). */
export function rhumbNorthEastM(a: TrackFix, b: TrackFix): [number, number] {
  const dLat = b.latRad - a.latRad;
  const dLng = wrapPi(b.lngRad - a.lngRad);
  const dPsi = Math.log(Math.tan(Math.PI / 4 + b.latRad / 2) / Math.tan(Math.PI / 4 + a.latRad / 2));
  const q = Math.abs(dPsi) > 1e-12 ? dLat / dPsi : Math.cos(a.latRad);
  return [dLat * EARTH_RADIUS_M, q * dLng * EARTH_RADIUS_M];
}

export class RecordedTrackModel implements ShipModel {
  readonly type = 'recorded';
  readonly stateSize = 5;
  private readonly t: Float64Array;
  private readonly vN: Float64Array;
  private readonly vE: Float64Array;
  private readonly rate: Float64Array;
  /** North/east from the first fix (sums of the rhumb legs), m, at each fix. */
  private readonly cumN: Float64Array;
  private readonly cumE: Float64Array;
  /** Heading at each fix, unwrapped (continuous). */
  readonly headingsRad: Float64Array;
  private curN = 0;
  private curE = 0;
  private k = 0;

  constructor(
    fixes: readonly TrackFix[],
    readonly lengthM: number,
  ) {
    if (fixes.length === 0) throw new RangeError('a recorded track needs at least one fix');
    const n = fixes.length;
    this.t = Float64Array.from(fixes, (f) => f.tS);
    for (let i = 1; i < n; i++)
      if (!(this.t[i] > this.t[i - 1])) throw new RangeError(`fix ${i}: times must increase`);
    this.vN = new Float64Array(n);
    this.vE = new Float64Array(n);
    this.rate = new Float64Array(n);
    this.cumN = new Float64Array(n);
    this.cumE = new Float64Array(n);
    const ne = (i: number) => rhumbNorthEastM(fixes[i], fixes[i + 1]);
    // Headings: as reported; missing ones from the leg's course (the next leg's at the last fix).
    const legCourse = (i: number) => {
      const [dn, de] = ne(Math.min(i, n - 2));
      return Math.atan2(de, dn);
    };
    const raw = fixes.map((f, i) =>
      Number.isFinite(f.headingRad) ? f.headingRad : n > 1 ? legCourse(i) : 0,
    );
    this.headingsRad = new Float64Array(n);
    this.headingsRad[0] = raw[0];
    for (let i = 1; i < n; i++) this.headingsRad[i] = this.headingsRad[i - 1] + wrapPi(raw[i] - raw[i - 1]);
    for (let i = 0; i + 1 < n; i++) {
      const dt = this.t[i + 1] - this.t[i];
      const [dn, de] = ne(i);
      this.vN[i] = dn / dt;
      this.vE[i] = de / dt;
      this.rate[i] = (this.headingsRad[i + 1] - this.headingsRad[i]) / dt;
      this.cumN[i + 1] = this.cumN[i] + dn;
      this.cumE[i + 1] = this.cumE[i] + de;
    }
  }

  /** Segment at time tS: −1 before the first fix, i for [t_i, t_{i+1}), n−1 from the last fix on. */
  private segment(tS: number): number {
    const t = this.t;
    const n = t.length;
    if (tS < t[0]) return -1;
    let k = this.k;
    if (k < 0 || k >= n || t[k] > tS) k = 0;
    while (k + 1 < n && t[k + 1] <= tS) k++;
    this.k = k;
    return k;
  }

  initState(out: Float64Array): void {
    out.fill(0);
    out[IDX_PSI] = this.headingsRad[0];
  }

  derivatives(y: Float64Array, _rudderRad: number, dydt: Float64Array): void {
    const tS = y[IDX_T];
    const k = this.segment(tS);
    const last = this.t.length - 1;
    const moving = k >= 0 && k < last;
    const j = k < 0 ? 0 : k;
    const into = moving ? tS - this.t[k] : 0;
    const rate = moving ? this.rate[k] : 0;
    // Nominal position and heading on the track at tS, and the pull toward them.
    const nomN = this.cumN[j] + (moving ? this.vN[k] * into : 0);
    const nomE = this.cumE[j] + (moving ? this.vE[k] * into : 0);
    const nomPsi = this.headingsRad[j] + rate * into;
    const [wn, we] = this.waterVelocity(y);
    dydt[IDX_NORTH] = wn + (nomN - y[IDX_NORTH]) / HOLD_S;
    dydt[IDX_EAST] = we + (nomE - y[IDX_EAST]) / HOLD_S;
    dydt[IDX_PSI] = rate + (nomPsi - y[IDX_PSI]) / HOLD_S;
    dydt[IDX_R] = (rate - y[IDX_R]) / ROT_LAG_S;
    dydt[IDX_T] = 1;
  }

  /** Through the water (the World adds the current back for speed and course over ground). */
  speedMps(y: Float64Array): number {
    const [n, e] = this.waterVelocity(y);
    return Math.hypot(n, e);
  }

  driftRad(y: Float64Array): number {
    const [n, e] = this.waterVelocity(y);
    // Course through the water = ψ − β; at rest, no drift.
    return n === 0 && e === 0 ? 0 : wrapPi(y[IDX_PSI] - Math.atan2(e, n));
  }

  private waterVelocity(y: Float64Array): [number, number] {
    const k = this.segment(y[IDX_T]);
    const moving = k >= 0 && k < this.t.length - 1;
    return moving ? [this.vN[k] - this.curN, this.vE[k] - this.curE] : [-this.curN, -this.curE];
  }

  setAmbient(_wN: number, _wE: number, currentNorthMps: number, currentEastMps: number): void {
    this.curN = currentNorthMps;
    this.curE = currentEastMps;
  }
}
