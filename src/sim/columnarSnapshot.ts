/**
 * The page's per-frame snapshot of a World without one object per ship per frame:
 * every ship's values are in `columns` (World.columns(), typed arrays filled in place), and a
 * ship's full ShipSnapshot object is built only when someone asks for it — `ship(i)` for the own
 * and selected ships the readouts and charts need, `ships` (all of them, once) for the rare reader
 * of every object (a fit, an NMEA bridge, the tests).
 *
 * The columns are the world's reused buffer and objects are built from the world on demand, so a
 * columnar snapshot holds the state it was taken at only until the world steps again: readers use
 * the latest one (the controller publishes after the frame's steps), not one kept from before.
 */
import type { ShipSnapshot, WorldSnapshot } from './ship';
import type { World } from './world/world';
import type { WorldColumns } from './worldColumns';

export class ColumnarSnapshot implements WorldSnapshot {
  readonly tS: number;
  readonly stepCount: number;
  readonly columns: WorldColumns;
  private all: ShipSnapshot[] | null = null;
  private readonly built = new Map<number, ShipSnapshot>();

  constructor(private readonly world: World) {
    this.columns = world.columns();
    this.tS = this.columns.tS;
    this.stepCount = this.columns.stepCount;
  }

  /** Ship `index`'s object (built once, on first ask), or undefined when there is no such ship. */
  ship(index: number): ShipSnapshot | undefined {
    if (!Number.isInteger(index) || index < 0 || index >= this.columns.count) return undefined;
    if (this.all) return this.all[index];
    let s = this.built.get(index);
    if (!s) {
      s = this.world.shipSnapshot(index);
      this.built.set(index, s);
    }
    return s;
  }

  get ships(): readonly ShipSnapshot[] {
    if (!this.all) {
      const all: ShipSnapshot[] = [];
      for (let i = 0; i < this.columns.count; i++) all.push(this.built.get(i) ?? this.world.shipSnapshot(i));
      this.all = all;
    }
    return this.all;
  }
}
