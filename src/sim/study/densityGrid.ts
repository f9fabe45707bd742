/**
 * Where a study's ship time and events fall: square cells of `gridM` on a local equirectangular
 * grid anchored at a reference point (the scenario's first ship's start, the same for every run
 * and variant): row = ⌊Δlat·R / gridM⌋, column = ⌊Δlng·R·cos(lat_ref) / gridM⌋ with Δlng wrapped
 * to (−π, π]. Cells are kept sparse, keyed by (row, column). Pure, SI and radians.
 */
import { EARTH_RADIUS_M } from '../../geo/spherical';
import { wrapRadPi } from '../../units/units';

/** One cell's tallies: ship time (h), collisions, groundings, then near misses per threshold. */
export interface DensityCell {
  readonly row: number;
  readonly col: number;
  shipHours: number;
  collisions: number;
  groundings: number;
  nearMisses: number[];
}

export class DensityGrid {
  private readonly cells = new Map<string, DensityCell>();
  private readonly cosRef: number;

  constructor(
    readonly refLatRad: number,
    readonly refLngRad: number,
    readonly gridM: number,
    readonly thresholds: number,
  ) {
    this.cosRef = Math.max(Math.cos(refLatRad), 1e-6);
  }

  /** The cell holding a position (made when new). */
  cellAt(latRad: number, lngRad: number): DensityCell {
    const row = Math.floor(((latRad - this.refLatRad) * EARTH_RADIUS_M) / this.gridM);
    const col = Math.floor((wrapRadPi(lngRad - this.refLngRad) * EARTH_RADIUS_M * this.cosRef) / this.gridM);
    const key = `${row},${col}`;
    let c = this.cells.get(key);
    if (!c) {
      c = {
        row,
        col,
        shipHours: 0,
        collisions: 0,
        groundings: 0,
        nearMisses: new Array(this.thresholds).fill(0),
      };
      this.cells.set(key, c);
    }
    return c;
  }

  /** The cell's corners, rad: south, west, north, east. */
  bounds(row: number, col: number): [number, number, number, number] {
    const dLat = this.gridM / EARTH_RADIUS_M;
    const dLng = this.gridM / (EARTH_RADIUS_M * this.cosRef);
    return [
      this.refLatRad + row * dLat,
      this.refLngRad + col * dLng,
      this.refLatRad + (row + 1) * dLat,
      this.refLngRad + (col + 1) * dLng,
    ];
  }

  /** Every cell, by row then column (the same order whatever the order of additions). */
  sorted(): DensityCell[] {
    return [...this.cells.values()].sort((a, b) => a.row - b.row || a.col - b.col);
  }

  /** Adds another grid's tallies (of the same anchor and size) cell by cell. */
  add(cells: readonly DensityCell[]): void {
    for (const c of cells) {
      const key = `${c.row},${c.col}`;
      let mine = this.cells.get(key);
      if (!mine) {
        mine = {
          row: c.row,
          col: c.col,
          shipHours: 0,
          collisions: 0,
          groundings: 0,
          nearMisses: new Array(this.thresholds).fill(0),
        };
        this.cells.set(key, mine);
      }
      mine.shipHours += c.shipHours;
      mine.collisions += c.collisions;
      mine.groundings += c.groundings;
      for (let t = 0; t < this.thresholds; t++) mine.nearMisses[t] += c.nearMisses[t];
    }
  }
}
