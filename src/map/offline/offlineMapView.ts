/**
 * The offline map (the default provider; needs no network and no tiles): Leaflet on a sea-coloured
 * background with the bundled Natural Earth land (landLayer.ts), a labelled graticule, a metric +
 * nautical scale bar, optional user-given XYZ tiles, and the ships: trail (decimated, trail.ts) and
 * hull to scale or heading symbol (hull.ts) above the land: the trails on a canvas of their own drawn
 * from the trails' typed storage (trailCanvasLayer.ts), each trail's last segment and the outlines
 * on a Leaflet canvas renderer in front (offlineShipDrawer.ts). Per frame nothing is allocated per
 * trail vertex, and the JS heap holds no object per vertex.
 *
 * Leaflet's keyboard handler is off (`keyboard: false`): the arrow keys steer the ship.
 * Longitudes: clicks are reported wrapped to (−180, 180]; ships and trails are drawn with
 * continuous longitudes near the view, so a run across the antimeridian stays one line.
 *
 * Traffic: every ship is drawn on one canvas (trafficCanvasLayer.ts, TrafficPainter); only the own
 * and selected ships keep their Leaflet trail and outline. A click is hit-tested against the
 * canvas first: on a ship it selects it, elsewhere it is a map click.
 */
import L from 'leaflet';
import 'leaflet/dist/leaflet.css';
import './offlineMap.css';

import type { LatLngDeg } from '../../geo/geodesy';
import { wrapLngDeg } from '../../geo/spherical';
import type { WorldSnapshot } from '../../sim/ship';
import type { MapAnnotation, MapEventMarker, MapInspection, MapShipStyle, MapView } from '../mapView';
import { unwrappedLngs, type GeoBounds } from '../traffic/bounds';
import type { DrawStats } from '../traffic/trafficPainter';
import { TrafficScene } from '../traffic/trafficScene';
import { TrafficCanvasLayer } from './trafficCanvasLayer';
import { ShipLayers } from '../shipLayers';
import { ARROW_COLORS, EnvironmentArrows, type ArrowKind } from '../environmentArrows';
import { unwrapLngDeg } from '../trail';
import { Graticule } from './graticule';
import { offlineShipDrawer, type OfflineShipDrawing } from './offlineShipDrawer';
import { TrailCanvasLayer } from './trailCanvasLayer';
import { LandLayer } from './landLayer';
import { ScaleBar } from './scaleBar';
import { addTileLayers, parseTileUrls } from './tiles';

export interface OfflineMapOptions {
  /** XYZ tile URL template(s), see tiles.ts. */
  readonly tileUrl?: string;
  readonly center?: LatLngDeg;
  readonly zoom?: number;
  /** Called with a human sentence when something the user should know about fails (e.g. land data). */
  readonly onNotice?: (message: string) => void;
}

/** Off Chittagong, the Bay of Bengal: where the original MTS's users start. */
export const DEFAULT_CENTER: LatLngDeg = { lat: 21.5, lng: 90.5 };
export const DEFAULT_ZOOM = 5;

export class OfflineMapView implements MapView, MapInspection {
  readonly provider = 'offline' as const;
  readonly geodesy = undefined;
  private readonly map: L.Map;
  private readonly shipRenderer: L.Canvas;
  private readonly land: LandLayer;
  private readonly graticule: Graticule;
  private readonly tiles: L.TileLayer[];
  private readonly trails: TrailCanvasLayer;
  private readonly ships: ShipLayers<OfflineShipDrawing>;
  private readonly annotations = L.layerGroup();
  private readonly traffic = new TrafficScene();
  private readonly trafficLayer: TrafficCanvasLayer;
  private readonly arrowLines: Record<ArrowKind, L.Polyline | null> = { wind: null, current: null };
  private readonly arrowPaths: Record<ArrowKind, readonly LatLngDeg[] | null> = { wind: null, current: null };
  private readonly arrows: EnvironmentArrows;
  private startMarker: L.CircleMarker | null = null;
  private clickHandler: ((p: LatLngDeg) => void) | null = null;
  private readonly resizeObserver: ResizeObserver | null;

  constructor(
    private readonly container: HTMLElement,
    opts: OfflineMapOptions = {},
  ) {
    container.classList.add('mts-offline-map');
    const center = opts.center ?? DEFAULT_CENTER;
    this.map = L.map(container, {
      keyboard: false,
      preferCanvas: true,
      worldCopyJump: false,
      minZoom: 1,
      maxZoom: 19,
      zoomControl: true,
      attributionControl: true,
    }).setView([center.lat, center.lng], opts.zoom ?? DEFAULT_ZOOM);
    this.map.attributionControl.addAttribution(
      'Land © <a href="https://www.naturalearthdata.com">Natural Earth</a>',
    );
    container.dataset.mtsProvider = 'offline';

    this.land = new LandLayer(this.map, opts.onNotice);
    this.tiles = addTileLayers(this.map, parseTileUrls(opts.tileUrl));
    this.map.createPane('mtsGraticule').style.zIndex = '300';
    this.graticule = new Graticule(this.map, L.canvas({ pane: 'mtsGraticule', padding: 0.3 }));
    this.map.addControl(new ScaleBar());

    this.map.createPane('mtsShips').style.zIndex = '450';
    this.shipRenderer = L.canvas({ pane: 'mtsShips', padding: 0.3 });
    this.trails = new TrailCanvasLayer(this.map);
    const drawer = offlineShipDrawer({
      map: this.map,
      renderer: this.shipRenderer,
      trails: this.trails,
      added: () => this.bringShipsToFront(),
    });
    this.ships = new ShipLayers(drawer, {
      trailOptions: () => ({ nearLngDeg: this.map.getCenter().lng }),
    });
    this.annotations.addTo(this.map);
    this.trafficLayer = new TrafficCanvasLayer(this.map, this.traffic.painter);
    // Leaflet measures its container only on a window resize: the panels around the map (e.g. the
    // traffic strip below it, a notice above it) change its size too, and a stale size puts the
    // centre off. (Leaflet keeps the centre where it was.)
    this.resizeObserver =
      typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => this.map.invalidateSize());
    this.resizeObserver?.observe(container);

    this.map.on('click', (e: L.LeafletMouseEvent) => {
      if (this.traffic.click(e.containerPoint.x, e.containerPoint.y)) return;
      this.clickHandler?.({ lat: e.latlng.lat, lng: wrapLngDeg(e.latlng.lng) });
    });
    // The heading symbol's size is fixed in pixels: redraw outlines when the scale changes.
    this.map.on('zoomend', () => this.ships.redrawOutlines());
    this.map.on('moveend', () => {
      this.ships.recentre(this.map.getCenter().lng);
      this.trails.flush();
    });
    // Wind and current arrows at the steered ship, a fixed size in pixels: redrawn on zoom too.
    this.arrows = new EnvironmentArrows({
      zoom: () => this.map.getZoom(),
      setArrow: (kind, path) => this.setArrow(kind, path),
    });
    this.map.on('zoomend', () => this.arrows.redraw());
  }

  private setArrow(kind: ArrowKind, path: readonly LatLngDeg[] | null): void {
    if (path === null && this.arrowPaths[kind] === null) return;
    this.arrowPaths[kind] = path;
    const line = this.arrowLines[kind];
    if (!path) {
      line?.remove();
      this.arrowLines[kind] = null;
      return;
    }
    const ref = this.map.getCenter().lng;
    const latlngs = path.map((p) => L.latLng(p.lat, unwrapLngDeg(p.lng, ref)));
    if (line) line.setLatLngs(latlngs);
    else
      this.arrowLines[kind] = L.polyline(latlngs, {
        renderer: this.shipRenderer,
        color: ARROW_COLORS[kind],
        weight: 3,
        opacity: 0.95,
        lineCap: 'round',
        lineJoin: 'round',
        interactive: false,
      }).addTo(this.map);
  }

  environmentArrows(): Readonly<Record<ArrowKind, readonly LatLngDeg[] | null>> {
    return { ...this.arrowPaths };
  }

  onClick(handler: (p: LatLngDeg) => void): void {
    this.clickHandler = handler;
  }

  setStartMarker(p: LatLngDeg | null): void {
    this.startMarker?.remove();
    this.startMarker = null;
    if (!p) return;
    const lng = unwrapLngDeg(p.lng, this.map.getCenter().lng);
    this.startMarker = L.circleMarker([p.lat, lng], {
      renderer: this.shipRenderer,
      radius: 6,
      color: '#102a43',
      weight: 2,
      fillColor: '#ffffff',
      fillOpacity: 1,
      interactive: false,
    })
      .bindTooltip('Start', { permanent: true, direction: 'right', offset: [8, 0], className: 'mts-label' })
      .addTo(this.map);
    this.bringShipsToFront();
  }

  update(snapshot: WorldSnapshot): void {
    this.ships.update(this.traffic.update(snapshot));
    // A trail thinned or a ship gone: the trail canvas is redrawn now, with the tails just moved.
    this.trails.flush();
    this.arrows.update(snapshot);
    this.trafficLayer.redrawIfChanged();
  }

  clear(): void {
    this.arrows.clear();
    this.ships.clear();
    this.trails.flush();
    this.traffic.clear();
    this.trafficLayer.redraw();
  }

  fitBounds(b: GeoBounds, paddingPx = 40): void {
    // The panels round the map may have just changed its size: measure it now, not at the next frame.
    this.map.invalidateSize();
    const [west, east] = unwrappedLngs(b);
    this.map.fitBounds(
      [
        [b.south, west],
        [b.north, east],
      ],
      { padding: [paddingPx, paddingPx], animate: false },
    );
  }

  panTo(p: LatLngDeg): void {
    this.map.panTo([p.lat, unwrapLngDeg(p.lng, this.map.getCenter().lng)], { animate: false });
  }

  setShipStyle(style: MapShipStyle): void {
    this.traffic.setShipStyle(style);
    // Ships gaining or losing a trail get (or lose) their outline now, not at the next snapshot.
    const last = this.traffic.lastSnapshot;
    if (last) this.ships.update(this.traffic.update(last));
    this.trails.flush();
    this.trafficLayer.redraw();
  }

  onShipClick(handler: ((index: number) => void) | null): void {
    this.traffic.onShipClick(handler);
  }

  setEventMarkers(list: readonly MapEventMarker[], highlightId: number | null = null): void {
    this.traffic.setEventMarkers(list, highlightId);
    // Drawn once in the next frame: the encounter worker's answers can bring several lists a frame.
    this.trafficLayer.requestRedraw();
  }

  trafficStats(): DrawStats {
    return this.traffic.painter.last;
  }

  shipScreenPoint(index: number): { x: number; y: number } | null {
    return this.traffic.screenPoint(index);
  }

  setFollow(on: boolean): void {
    this.ships.setFollow(on);
  }

  setView(center: LatLngDeg, zoom: number): void {
    this.map.setView([center.lat, center.lng], zoom);
  }

  setAnnotations(list: readonly MapAnnotation[]): void {
    this.annotations.clearLayers();
    const refLng = this.map.getCenter().lng;
    for (const a of list) {
      L.circleMarker([a.latDeg, unwrapLngDeg(a.lngDeg, refLng)], {
        renderer: this.shipRenderer,
        radius: 4,
        color: '#102a43',
        weight: 1.5,
        fillColor: '#ffd166',
        fillOpacity: 1,
        interactive: false,
      })
        .bindTooltip(a.label, { permanent: true, direction: 'top', offset: [0, -6], className: 'mts-label' })
        .addTo(this.annotations);
    }
  }

  trailVertexCount(index: number): number {
    return this.ships.trailVertexCount(index);
  }

  trailPoints(index: number): LatLngDeg[] {
    return this.ships.trailPoints(index);
  }

  destroy(): void {
    this.clear();
    this.resizeObserver?.disconnect();
    this.trafficLayer.destroy();
    this.trails.destroy();
    this.land.destroy();
    this.graticule.destroy();
    for (const t of this.tiles) t.remove();
    this.map.remove();
    this.container.classList.remove('mts-offline-map');
    delete this.container.dataset.mtsProvider;
    delete this.container.dataset.mtsLand;
  }

  /** Canvas draws in insertion order: keep the start marker above trails and the ships above all. */
  private bringShipsToFront(): void {
    this.startMarker?.bringToFront();
    for (const d of this.ships.graphics()) d.outline.bringToFront();
  }
}

export function createOfflineMapView(container: HTMLElement, opts: OfflineMapOptions = {}): OfflineMapView {
  return new OfflineMapView(container, opts);
}
