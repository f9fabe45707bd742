/**
 * The Google Maps provider behind MapView, against the documented Maps JavaScript API:
 * a google.maps.Map of the chosen type (roadmap / satellite / hybrid / terrain) with its keyboard
 * shortcuts off (the arrow keys steer the ship); per ship a Polyline trail whose path (an MVCArray)
 * is extended in place with the decimated positions (trail.ts: push / setAt on the tail, setPath
 * only after thinning; a pass over a pole starts a new Polyline, so no line runs along the map's
 * edge between the two sides) and a Polygon hull to scale or heading symbol (hull.ts, corners from Google's
 * computeOffset); markers for the start and the annotations (googleMarkers.ts).
 *
 * Traffic: every ship is drawn on one canvas in an OverlayView (googleTrafficOverlay.ts,
 * TrafficPainter); only the own and selected ships keep their Polyline trail and Polygon outline.
 * A map click is hit-tested against the canvas first: on a ship it selects it.
 *
 * Map ID: only the user's own (Settings or VITE_GOOGLE_MAPS_MAP_ID). With one, markers are
 * AdvancedMarkerElement (unless the map reports advanced markers unavailable, e.g. a wrong ID); without
 * one, no mapId is passed and the classic Marker is used, which needs none. Google's DEMO_MAP_ID "is not
 * intended for use in production applications", so it is never used.
 *
 * Follow: the camera is moved with `moveCamera({ center })` ("Immediately sets the map's camera to
 * the target camera options, without animation"); `panTo` animates small changes ("If the change is
 * less than both the width and height of the map, the transition will be smoothly animated"), so
 * called every frame it lags and jitters — it is used only for the one-off jump when follow is
 * switched on (Maps JavaScript API reference, google.maps.Map).
 */
import type { LatLngDeg } from '../../geo/geodesy';
import type { WorldSnapshot } from '../../sim/ship';
import { metresPerPixel } from '../hull';
import type { MapAnnotation, MapEventMarker, MapInspection, MapShipStyle, MapView } from '../mapView';
import type { GeoBounds } from '../traffic/bounds';
import type { DrawStats } from '../traffic/trafficPainter';
import { TrafficScene } from '../traffic/trafficScene';
import { ScreenProjection } from '../traffic/webMercator';
import { createGoogleTrafficOverlay, type GoogleTrafficOverlay } from './googleTrafficOverlay';
import { shipColor } from '../../style/palette';
import { ShipLayers, type ShipDrawer } from '../shipLayers';
import { poleGapAfter, type TrailPath } from '../trail';
import { ARROW_COLORS, EnvironmentArrows, type ArrowKind } from '../environmentArrows';
import { googleGeodesy } from './googleGeodesy';
import type { GoogleLibraries } from './googleLoader';
import { markerFactory, type MarkerFactory, type MarkerKind, type PlacedMarker } from './googleMarkers';

export type GoogleMapType = 'roadmap' | 'satellite' | 'hybrid' | 'terrain';
export const GOOGLE_MAP_TYPES: readonly GoogleMapType[] = ['roadmap', 'satellite', 'hybrid', 'terrain'];

export interface GoogleMapOptions {
  readonly mapType?: string;
  readonly center?: LatLngDeg;
  readonly zoom?: number;
  /** The user's own map ID (empty or absent: none, classic markers). */
  readonly mapId?: string;
}

/** One ship's drawn objects: its trail and its hull or symbol. */
interface ShipDrawing {
  /** The trail's lines: one, or one more for each pass over a pole (the gap is not drawn). */
  readonly lines: google.maps.Polyline[];
  readonly outline: google.maps.Polygon;
  readonly trail: TrailPath;
  readonly color: string;
}

export function toMapType(s: string | undefined): GoogleMapType {
  return GOOGLE_MAP_TYPES.includes(s as GoogleMapType) ? (s as GoogleMapType) : 'satellite';
}

export class GoogleMapView implements MapView, MapInspection {
  readonly provider = 'google' as const;
  readonly geodesy;
  private readonly map: google.maps.Map;
  private readonly ships: ShipLayers<ShipDrawing>;
  private readonly listeners: google.maps.MapsEventListener[] = [];
  private markerKind: MarkerKind;
  private makeMarker: MarkerFactory;
  private annotationList: readonly MapAnnotation[] = [];
  private annotations: PlacedMarker[] = [];
  private startPosition: LatLngDeg | null = null;
  private startMarker: PlacedMarker | null = null;
  private clickHandler: ((p: LatLngDeg) => void) | null = null;
  private readonly traffic = new TrafficScene();
  private readonly trafficOverlay: GoogleTrafficOverlay;
  private readonly arrowLines: Record<ArrowKind, google.maps.Polyline | null> = { wind: null, current: null };
  private readonly arrowPaths: Record<ArrowKind, readonly LatLngDeg[] | null> = { wind: null, current: null };
  private readonly arrows: EnvironmentArrows;
  /** The next keepCentred is the one-off jump of switching follow on (panTo, animated). */
  private followJump = false;

  constructor(
    private readonly container: HTMLElement,
    private readonly libs: GoogleLibraries,
    opts: GoogleMapOptions = {},
  ) {
    this.geodesy = googleGeodesy(libs.geometry.spherical, libs.core.LatLng);
    const center = opts.center ?? { lat: 21.5, lng: 90.5 };
    const mapId = opts.mapId?.trim() ?? '';
    this.map = new libs.maps.Map(container, {
      center: new libs.core.LatLng(center.lat, center.lng),
      zoom: opts.zoom ?? 5,
      mapTypeId: toMapType(opts.mapType),
      ...(mapId ? { mapId } : {}),
      keyboardShortcuts: false,
      clickableIcons: false,
      streetViewControl: false,
      scaleControl: true,
      gestureHandling: 'greedy',
    });
    this.markerKind = mapId ? 'advanced' : 'classic';
    this.makeMarker = markerFactory(libs, this.map, this.markerKind);
    this.ships = new ShipLayers(this.shipDrawer(), { geodesy: this.geodesy });
    this.trafficOverlay = createGoogleTrafficOverlay(libs, this.map, this.traffic.painter);
    // Wind and current arrows at the steered ship (map/environmentArrows.ts), in Google's geodesy.
    this.arrows = new EnvironmentArrows(
      { zoom: () => this.map.getZoom() ?? 5, setArrow: (kind, path) => this.setArrow(kind, path) },
      this.geodesy,
    );
    container.dataset.mtsProvider = 'google';
    container.dataset.mtsMarkers = this.markerKind;
    this.listeners.push(
      this.map.addListener('click', (e: google.maps.MapMouseEvent) => {
        if (!e.latLng) return;
        const p = new ScreenProjection(this.trafficOverlay.viewport());
        if (this.traffic.click(p.x(e.latLng.lng()), p.y(e.latLng.lat()))) return;
        this.clickHandler?.({ lat: e.latLng.lat(), lng: e.latLng.lng() });
      }),
      this.map.addListener('zoom_changed', () => this.ships.redrawOutlines()),
      this.map.addListener('zoom_changed', () => this.arrows.redraw()),
      // A map ID that does not allow advanced markers (wrong ID, or a style without them): classic ones.
      this.map.addListener('mapcapabilities_changed', () => {
        if (
          this.markerKind === 'advanced' &&
          this.map.getMapCapabilities().isAdvancedMarkersAvailable === false
        )
          this.useMarkers('classic');
      }),
    );
  }

  onClick(handler: (p: LatLngDeg) => void): void {
    this.clickHandler = handler;
  }

  setStartMarker(p: LatLngDeg | null): void {
    this.startMarker?.remove();
    this.startPosition = p;
    this.startMarker = p ? this.makeMarker(p, 'Start', '#ffffff') : null;
  }

  update(snapshot: WorldSnapshot): void {
    this.ships.update(this.traffic.update(snapshot));
    this.arrows.update(snapshot);
    this.trafficOverlay.redraw();
  }

  private setArrow(kind: ArrowKind, path: readonly LatLngDeg[] | null): void {
    if (path === null && this.arrowPaths[kind] === null) return;
    this.arrowPaths[kind] = path;
    const line = this.arrowLines[kind];
    if (!path) {
      line?.setMap(null);
      this.arrowLines[kind] = null;
      return;
    }
    const { core, maps } = this.libs;
    const latlngs = path.map((p) => new core.LatLng(p.lat, p.lng));
    if (line) line.setPath(latlngs);
    else
      this.arrowLines[kind] = new maps.Polyline({
        map: this.map,
        path: latlngs,
        strokeColor: ARROW_COLORS[kind],
        strokeOpacity: 0.95,
        strokeWeight: 3,
        clickable: false,
        zIndex: 30,
      });
  }

  environmentArrows(): Readonly<Record<ArrowKind, readonly LatLngDeg[] | null>> {
    return { ...this.arrowPaths };
  }

  clear(): void {
    this.arrows.clear();
    this.ships.clear();
    this.traffic.clear();
    this.trafficOverlay.drawNow();
  }

  fitBounds(b: GeoBounds, paddingPx = 40): void {
    // A LatLngBounds literal with west > east crosses the antimeridian, as ours does.
    this.map.fitBounds({ south: b.south, west: b.west, north: b.north, east: b.east }, paddingPx);
  }

  panTo(p: LatLngDeg): void {
    this.map.panTo({ lat: p.lat, lng: p.lng });
  }

  setShipStyle(style: MapShipStyle): void {
    this.traffic.setShipStyle(style);
    // Ships gaining or losing a trail get (or lose) their outline now, not at the next snapshot.
    const last = this.traffic.lastSnapshot;
    if (last) this.ships.update(this.traffic.update(last));
    this.trafficOverlay.drawNow();
  }

  onShipClick(handler: ((index: number) => void) | null): void {
    this.traffic.onShipClick(handler);
  }

  setEventMarkers(list: readonly MapEventMarker[], highlightId: number | null = null): void {
    this.traffic.setEventMarkers(list, highlightId);
    this.trafficOverlay.redraw();
  }

  trafficStats(): DrawStats {
    return this.traffic.painter.last;
  }

  shipScreenPoint(index: number): { x: number; y: number } | null {
    return this.traffic.screenPoint(index);
  }

  setFollow(on: boolean): void {
    this.followJump = on;
    this.ships.setFollow(on);
    this.followJump = false;
  }

  setView(center: LatLngDeg, zoom: number): void {
    this.map.moveCamera({ center: new this.libs.core.LatLng(center.lat, center.lng), zoom });
  }

  setAnnotations(list: readonly MapAnnotation[]): void {
    for (const m of this.annotations) m.remove();
    this.annotationList = list;
    this.annotations = list.map((a) => this.makeMarker({ lat: a.latDeg, lng: a.lngDeg }, a.label, '#ffd166'));
  }

  trailVertexCount(index: number): number {
    return this.ships.trailVertexCount(index);
  }

  trailPoints(index: number): LatLngDeg[] {
    return this.ships.trailPoints(index);
  }

  destroy(): void {
    this.clear();
    this.trafficOverlay.destroy();
    this.setStartMarker(null);
    this.setAnnotations([]);
    for (const l of this.listeners) l.remove();
    this.listeners.length = 0;
    this.container.replaceChildren();
    delete this.container.dataset.mtsProvider;
    delete this.container.dataset.mtsMarkers;
  }

  private useMarkers(kind: MarkerKind): void {
    this.markerKind = kind;
    this.container.dataset.mtsMarkers = kind;
    this.makeMarker = markerFactory(this.libs, this.map, kind);
    this.setStartMarker(this.startPosition);
    this.setAnnotations(this.annotationList);
  }

  /**
   * Draws the ships: per ship a Polyline trail whose path (an MVCArray) is extended in place
   * (push, setAt on the tail; setPath only after thinning) and a Polygon outline above it.
   */
  private shipDrawer(): ShipDrawer<ShipDrawing> {
    const { core, maps } = this.libs;
    const map = this.map;
    // Google's polyline path holds one LatLng per vertex (its API has no other form).
    const latLngAt = (t: TrailPath, i: number) => new core.LatLng(t.latDegAt(i), t.lngDegAt(i));
    const trailLine = (color: string) =>
      new maps.Polyline({
        map,
        path: [],
        strokeColor: color,
        strokeOpacity: 0.9,
        strokeWeight: 2,
        clickable: false,
        zIndex: 10,
      });
    // The whole trail, one Polyline per part between pole gaps (a Polyline has no gaps of its own).
    const rebuildLines = (d: ShipDrawing) => {
      let part = 0;
      let path: google.maps.LatLng[] = [];
      const flush = () => {
        if (part === d.lines.length) d.lines.push(trailLine(d.color));
        d.lines[part++].setPath(path);
        path = [];
      };
      for (let i = 0; i < d.trail.length; i++) {
        path.push(latLngAt(d.trail, i));
        if (poleGapAfter(d.trail, i)) flush();
      }
      flush();
      for (const line of d.lines.splice(part)) line.setMap(null);
    };
    return {
      create: (index, trail) => {
        const color = shipColor(index);
        const line = trailLine(color);
        const outline = new maps.Polygon({
          map,
          paths: [],
          strokeColor: '#111111',
          strokeWeight: 1,
          fillColor: color,
          fillOpacity: 0.9,
          clickable: false,
          zIndex: 20,
        });
        return { lines: [line], outline, trail, color };
      },
      appendTrail: (d) => {
        const n = d.trail.length;
        if (n >= 2 && poleGapAfter(d.trail, n - 2)) return rebuildLines(d);
        d.lines[d.lines.length - 1].getPath().push(latLngAt(d.trail, n - 1));
      },
      moveTrailTail: (d) => {
        const path = d.lines[d.lines.length - 1].getPath();
        path.setAt(path.getLength() - 1, latLngAt(d.trail, d.trail.length - 1));
      },
      rebuildTrail: (d) => rebuildLines(d),
      setOutline: (d, points) => d.outline.setPath(points.map((p) => new core.LatLng(p.lat, p.lng))),
      setOutlineKind: (d, kind) =>
        d.outline.setOptions({ strokeColor: kind === 'hull' ? '#111111' : '#ffffff', strokeWeight: 1 }),
      remove: (d) => {
        for (const line of d.lines) line.setMap(null);
        d.outline.setMap(null);
      },
      zoom: () => map.getZoom() ?? 5,
      // Moves the camera (no animation) when the ship is more than two pixels off centre; the
      // one-off jump of switching follow on is a panTo (animated when short).
      keepCentred: (tail) => {
        const c = map.getCenter();
        const to = new core.LatLng(tail.lat, tail.lng);
        const mpp = metresPerPixel(tail.lat, map.getZoom() ?? 5);
        if (c && this.libs.geometry.spherical.computeDistanceBetween(c, to) <= 2 * mpp) return;
        if (this.followJump) map.panTo(to);
        else map.moveCamera({ center: to });
      },
    };
  }
}
