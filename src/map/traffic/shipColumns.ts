/**
 * The ships of one snapshot as columns of typed arrays — what the traffic canvas, its hit test
 * and the Traffic table read every frame without allocating per ship.
 *
 * `readShipColumns` is the ONE place that knows the snapshot's shape: from a columnar snapshot
 * (the running page: World.columns()) it copies typed arrays and builds no ship object; from a plain
 * one (the preview before Start, tests) it reads `WorldSnapshot.ships`. The arrays grow (doubling)
 * when a snapshot has more ships than they hold, so a steady run allocates nothing.
 */
import type { WorldSnapshot } from '../../sim/ship';
import type { WorldColumns } from '../../sim/worldColumns';
import { cogDegOf, sogKnOf } from '../../sim/overGround';

export class ShipColumns {
  /** Ships filled by the last read. */
  count = 0;
  /** Simulated time of the last read, s. */
  tS = 0;
  index = new Int32Array(0);
  latDeg = new Float64Array(0);
  lngDeg = new Float64Array(0);
  headingDeg = new Float64Array(0);
  /** Course over ground, degrees [0, 360). */
  cogDeg = new Float64Array(0);
  /** Speed over ground (with the current), knots. */
  sogKn = new Float64Array(0);
  lengthM = new Float64Array(0);
  breadthM = new Float64Array(0);
  /** 1 for an own ship (role "own", the default), 0 for traffic. */
  own = new Uint8Array(0);
  /** Names by row (strings are shared with the snapshot, not copied). */
  names: string[] = [];

  /** Makes room for `n` ships, keeping nothing (every column is rewritten by the next read). */
  ensure(n: number): void {
    if (this.index.length >= n) return;
    const cap = Math.max(16, 2 ** Math.ceil(Math.log2(n)));
    this.index = new Int32Array(cap);
    this.latDeg = new Float64Array(cap);
    this.lngDeg = new Float64Array(cap);
    this.headingDeg = new Float64Array(cap);
    this.cogDeg = new Float64Array(cap);
    this.sogKn = new Float64Array(cap);
    this.lengthM = new Float64Array(cap);
    this.breadthM = new Float64Array(cap);
    this.own = new Uint8Array(cap);
  }

  /** Row of ship `index` (world index), or −1. Rows are in world order, so usually row = index. */
  rowOf(index: number): number {
    if (index >= 0 && index < this.count && this.index[index] === index) return index;
    for (let r = 0; r < this.count; r++) if (this.index[r] === index) return r;
    return -1;
  }
}

/** Copies the snapshot's ships into `out` (the adapter: see the file comment). */
export function readShipColumns(snapshot: WorldSnapshot | null, out: ShipColumns): ShipColumns {
  if (snapshot?.columns) return readWorldColumns(snapshot.columns, out);
  const ships = snapshot?.ships ?? [];
  const n = ships.length;
  out.ensure(n);
  out.names.length = n;
  for (let i = 0; i < n; i++) {
    const s = ships[i];
    out.index[i] = s.index;
    out.latDeg[i] = s.latDeg;
    out.lngDeg[i] = s.lngDeg;
    out.headingDeg[i] = s.headingDeg;
    out.cogDeg[i] = cogDegOf(s);
    out.sogKn[i] = sogKnOf(s);
    out.lengthM[i] = s.lengthM;
    out.breadthM[i] = s.breadthM;
    out.own[i] = (s.role ?? 'own') === 'own' ? 1 : 0;
    out.names[i] = s.name;
  }
  out.count = n;
  out.tS = snapshot?.tS ?? 0;
  return out;
}

/** From the world's columns (rows = world indices; SOG/COG over ground, with the current). */
function readWorldColumns(w: WorldColumns, out: ShipColumns): ShipColumns {
  const n = w.count;
  out.ensure(n);
  out.names.length = n;
  for (let i = 0; i < n; i++) {
    out.index[i] = i;
    out.names[i] = w.names[i];
  }
  out.latDeg.set(w.latDeg.subarray(0, n));
  out.lngDeg.set(w.lngDeg.subarray(0, n));
  out.headingDeg.set(w.headingDeg.subarray(0, n));
  out.cogDeg.set(w.cogDeg.subarray(0, n));
  out.sogKn.set(w.sogKn.subarray(0, n));
  out.lengthM.set(w.lengthM.subarray(0, n));
  out.breadthM.set(w.breadthM.subarray(0, n));
  out.own.set(w.own.subarray(0, n));
  out.count = n;
  out.tS = w.tS;
  return out;
}
