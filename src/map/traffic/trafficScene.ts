/**
 * What both map views share for traffic (provider-neutral): the painter that draws every ship on
 * the canvas, which ships keep a trail on the provider's ship layer (the own ship and the selected
 * ones — the rest have none), the hit test of a map click, and the event markers.
 */
import type { ShipSnapshot, WorldSnapshot } from '../../sim/ship';
import { frameOfShips } from '../../sim/frame/frameRecord';
import { createWorldColumns } from '../../sim/worldColumns';
import type { MapEventMarker, MapShipStyle } from '../mapView';
import { TrafficPainter } from './trafficPainter';

export class TrafficScene {
  readonly painter = new TrafficPainter();
  /** null until told: every ship keeps its trail (the page as it was for a few ships). */
  private trailed: ReadonlySet<number> | null = null;
  private shipClick: ((index: number) => void) | null = null;
  private trailedOrder: number[] = [];
  private readonly trailedShips: ShipSnapshot[] = [];
  private readonly trailedColumns = createWorldColumns();
  /** The snapshot last drawn (to re-split it when the style changes). */
  lastSnapshot: WorldSnapshot | null = null;

  setShipStyle(style: MapShipStyle): void {
    this.trailed = new Set([...style.trailed, ...style.selected]);
    this.trailedOrder = [...this.trailed].sort((a, b) => a - b);
    this.painter.setStyle(this.trailed, style.selected);
  }

  onShipClick(handler: ((index: number) => void) | null): void {
    this.shipClick = handler;
  }

  setEventMarkers(list: readonly MapEventMarker[], highlightId: number | null): void {
    this.painter.setEvents(list, highlightId);
  }

  /** Reads the snapshot for the canvas; returns the part of it whose ships keep a trail. */
  update(snapshot: WorldSnapshot): WorldSnapshot {
    this.lastSnapshot = snapshot;
    this.painter.update(snapshot);
    const t = this.trailed;
    if (!t) return snapshot;
    this.trailedShips.length = 0;
    // Only the trailed ships' objects: a columnar snapshot builds no others.
    for (const i of this.trailedOrder) {
      const s = snapshot.ship(i);
      if (s) this.trailedShips.push(s);
    }
    // The same record shape, over columns of its own (reused: nothing allocated per ship).
    return frameOfShips(this.trailedShips, snapshot.tS, snapshot.stepCount, this.trailedColumns);
  }

  clear(): void {
    this.lastSnapshot = null;
    this.painter.update(null);
  }

  /** A click at container point (x, y): true if it picked a ship (and the handler was told). */
  click(xPx: number, yPx: number): boolean {
    if (!this.shipClick) return false;
    const index = this.painter.hitTest(xPx, yPx);
    if (index === null) return false;
    this.shipClick(index);
    return true;
  }

  /** Container point of ship `index` at the last draw, or null. */
  screenPoint(index: number): { x: number; y: number } | null {
    return this.painter.screenPoint(index);
  }
}
