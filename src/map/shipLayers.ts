/**
 * The ships on a map, provider-neutral (no Leaflet, no google.maps): per ship a Trail (trail.ts)
 * and the outline (hull to scale or heading symbol, hull.ts), kept in step with the snapshots.
 * Both map views use it; what is drawn, and how, is the provider's ShipDrawer.
 *
 * Per snapshot: each ship's position is pushed into its trail and the drawn path patched by what
 * changed (one point appended, the tail moved in place, or the whole path after thinning); its
 * outline is redrawn at the tail; ships no longer in the snapshot are removed; while following, the
 * first ship's tail is handed to the provider to keep centred.
 */
import type { Geodesy, LatLngDeg } from '../geo/geodesy';
import type { ShipSnapshot, WorldSnapshot } from '../sim/ship';
import { shipOutline } from './hull';
import { Trail, type TrailOptions, type TrailPath } from './trail';

export type OutlineKind = 'hull' | 'symbol';

/**
 * What a provider draws for the ships. `G` is its handle on one ship's drawn objects
 * (trail line and outline).
 */
export interface ShipDrawer<G> {
  /**
   * Creates the (empty) trail line and outline of ship `index`. `trail` is the ship's path, read
   * by index (no object per point) whenever the calls below say it changed; keep it.
   */
  create(index: number, trail: TrailPath): G;
  /** Called once the new ship is registered (it is then the last of `ShipLayers.graphics()`). */
  added?(g: G): void;
  /** One point was added at the end of the trail. */
  appendTrail(g: G): void;
  /** The last point of the trail (the moving tail) moved. */
  moveTrailTail(g: G): void;
  /** The trail was thinned or moved by 360°: draw it whole. */
  rebuildTrail(g: G): void;
  /** Redraws the outline through these corners. */
  setOutline(g: G, points: readonly LatLngDeg[]): void;
  /** The outline changed from hull to symbol or back (or was drawn the first time): restyle it. */
  setOutlineKind(g: G, kind: OutlineKind): void;
  /** Removes the ship's drawn objects from the map. */
  remove(g: G): void;
  /** The map's current zoom (for the outline's pixel scale). */
  zoom(): number;
  /** Keeps `p` centred: pans when it is off centre by more than the provider's tolerance. */
  keepCentred(p: LatLngDeg): void;
}

export interface ShipLayersOptions {
  /** Geodesy for the trails and outlines (default: our own spherical one). */
  readonly geodesy?: Geodesy;
  /** Options of a new ship's trail, asked when the ship first appears. */
  readonly trailOptions?: () => TrailOptions;
}

interface ShipState<G> {
  readonly trail: Trail;
  readonly graphics: G;
  kind: OutlineKind | null;
  /** Frame stamp of the last snapshot that had this ship (to find the ones gone). */
  seen: number;
}

export class ShipLayers<G> {
  private readonly ships = new Map<number, ShipState<G>>();
  private follow = false;
  private last: WorldSnapshot | null = null;
  private stamp = 0;

  constructor(
    private readonly drawer: ShipDrawer<G>,
    private readonly opts: ShipLayersOptions = {},
  ) {}

  /** Draws every ship of the snapshot, extends its trail, removes ships gone from it, follows. */
  update(snapshot: WorldSnapshot): void {
    this.last = snapshot;
    for (const s of snapshot.ships) {
      const d = this.state(s.index);
      const change = d.trail.push(s.latDeg, s.lngDeg, s.courseDeg);
      if (change === 'rebuild') this.drawer.rebuildTrail(d.graphics);
      else if (change === 'append') this.drawer.appendTrail(d.graphics);
      else if (change === 'tail') this.drawer.moveTrailTail(d.graphics);
      this.drawOutline(s);
    }
    // Indices are unique: as many ships drawn as in the snapshot means none is gone (the usual
    // frame: no pass, no allocation); else one pass by a frame stamp, not a search per ship.
    if (this.ships.size !== snapshot.ships.length) {
      const stamp = ++this.stamp;
      for (const s of snapshot.ships) this.ships.get(s.index)!.seen = stamp;
      for (const [index, d] of this.ships) if (d.seen !== stamp) this.removeShip(index);
    }
    if (this.follow) this.followFirst();
  }

  /** Redraws the outlines of the last snapshot (the symbol's size is fixed in pixels: on zoom). */
  redrawOutlines(): void {
    if (this.last) for (const s of this.last.ships) this.drawOutline(s);
  }

  /**
   * Moves every trail by whole turns of 360° so its tail is within 180° of `refLngDeg` (the view's
   * centre), and redraws what moved. Trails keep a continuous longitude across the antimeridian;
   * after a view jump of more than 180° (a fit to the fleet, a typed position) they would otherwise
   * sit 360° from the view and from the ships the traffic canvas draws near it.
   */
  recentre(refLngDeg: number): void {
    let moved = false;
    for (const d of this.ships.values()) {
      if (!d.trail.moveNear(refLngDeg)) continue;
      this.drawer.rebuildTrail(d.graphics);
      moved = true;
    }
    if (moved) this.redrawOutlines();
  }

  /** Removes every ship and trail. */
  clear(): void {
    for (const index of [...this.ships.keys()]) this.removeShip(index);
    this.last = null;
  }

  /** Keeps the first ship centred while on. */
  setFollow(on: boolean): void {
    this.follow = on;
    if (on) this.followFirst();
  }

  trailVertexCount(index: number): number {
    return this.ships.get(index)?.trail.length ?? 0;
  }

  /** Ship `index`'s trail points (copies; empty if it has none). */
  trailPoints(index: number): LatLngDeg[] {
    return this.ships.get(index)?.trail.toArray() ?? [];
  }

  /** The drawn objects of every ship, in the order the ships appeared. */
  *graphics(): IterableIterator<G> {
    for (const d of this.ships.values()) yield d.graphics;
  }

  private state(index: number): ShipState<G> {
    let d = this.ships.get(index);
    if (!d) {
      const trail = new Trail(this.opts.trailOptions?.() ?? {}, this.opts.geodesy);
      const graphics = this.drawer.create(index, trail);
      d = {
        trail,
        graphics,
        kind: null,
        seen: 0,
      };
      this.ships.set(index, d);
      this.drawer.added?.(graphics);
    }
    return d;
  }

  private drawOutline(s: ShipSnapshot): void {
    const d = this.ships.get(s.index);
    const tail = d?.trail.lastPoint();
    if (!d || !tail) return;
    const o = shipOutline(tail, s.headingDeg, s.lengthM, s.breadthM, this.drawer.zoom(), this.opts.geodesy);
    this.drawer.setOutline(d.graphics, o.points);
    if (o.kind !== d.kind) {
      d.kind = o.kind;
      this.drawer.setOutlineKind(d.graphics, o.kind);
    }
  }

  private removeShip(index: number): void {
    const d = this.ships.get(index);
    if (!d) return;
    this.drawer.remove(d.graphics);
    this.ships.delete(index);
  }

  private followFirst(): void {
    const first = this.last?.ships[0];
    const d = first ? this.ships.get(first.index) : undefined;
    const tail = d?.trail.lastPoint();
    if (tail) this.drawer.keepCentred(tail);
  }
}
