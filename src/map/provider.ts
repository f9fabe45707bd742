/**
 * Chooses the map provider. No API key → the offline map at once. A key → Google Maps, unless it
 * fails to load or takes longer than `timeoutMs` (default 5 s): then the offline map, with a
 * `notice` (a sentence for the page's role="status" element) saying why. The page does not reload,
 * so whatever the user typed stays. To switch later (settings panel), call `switchMapView`, which
 * destroys the current view and creates a new one in the same container.
 *
 * Both providers are loaded on demand (dynamic import), so the offline map's code and Leaflet
 * are not needed to show Google, and Google's loader is not fetched without a key.
 *
 * When Google refuses the key (it calls `gm_authFailure`, while loading or after the map is shown),
 * the offline map is shown with AUTH_FAILURE_NOTICE and `offerReload`; the failure is remembered for
 * the page (Google reports it only once), so every later attempt falls back at once with the same
 * notice. A corrected key takes effect only after a reload (the loader keeps its first key).
 */
import type { LatLngDeg } from '../geo/geodesy';
import type { InspectableMapView, MapView } from './mapView';

export interface MapSettingsInput {
  readonly apiKey?: string;
  readonly mapType?: string;
  readonly tileUrl?: string;
  /** The user's own Google map ID (empty: none; the adapter then uses classic markers). */
  readonly mapId?: string;
  /** How long to wait for Google Maps before falling back, ms (default 5000). */
  readonly timeoutMs?: number;
  readonly center?: LatLngDeg;
  readonly zoom?: number;
  /**
   * Google calls `gm_authFailure` after the script loaded when it refuses the key. If given, the
   * Google view is then replaced by the offline map and this is called with the new view; the old
   * view is already destroyed.
   */
  readonly onReplaced?: (result: MapViewResult) => void;
}

export interface MapViewResult {
  readonly view: InspectableMapView;
  /** Why the map shown is not the one asked for (or what else the user should know), if anything. */
  readonly notice?: string;
  /** The notice's remedy is a page reload (the page offers a Reload button; a reload keeps the run). */
  readonly offerReload?: boolean;
}

export const DEFAULT_GOOGLE_TIMEOUT_MS = 5000;

/** Shown when Google refuses the key: the causes Google's error page lists, and the remedy. */
export const AUTH_FAILURE_NOTICE =
  'Google Maps refused the API key, so the offline map is shown. Likely causes: the key is invalid, ' +
  'the Maps JavaScript API is not enabled for its project, this site is not among the key’s allowed ' +
  'referrers, or billing is not enabled. Fix the key (in Settings or the Google Cloud console), then ' +
  'reload the page: your inputs and run are kept.';

export const KEY_CHANGED_NOTICE =
  'Google Maps is still using the key it was first loaded with; reload the page to use the new key (your inputs and run are kept).';

/** The view last created in each container (so a late auth failure of an old view is ignored). */
const current = new WeakMap<HTMLElement, InspectableMapView>();
/** Unregisters the auth-failure listener of the Google view in a container (when it is replaced). */
const stopAuthListener = new WeakMap<HTMLElement, () => void>();

async function offline(
  container: HTMLElement,
  opts: MapSettingsInput,
  notice?: string,
  offerReload = false,
): Promise<MapViewResult> {
  const { createOfflineMapView } = await import('./offline/offlineMapView');
  container.replaceChildren();
  const view = createOfflineMapView(container, {
    tileUrl: opts.tileUrl,
    center: opts.center,
    zoom: opts.zoom,
  });
  current.set(container, view);
  if (!notice) return { view };
  return offerReload ? { view, notice, offerReload } : { view, notice };
}

export async function createMapView(
  container: HTMLElement,
  opts: MapSettingsInput = {},
): Promise<MapViewResult> {
  const key = opts.apiKey?.trim();
  if (!key) return offline(container, opts);
  const timeoutMs = opts.timeoutMs ?? DEFAULT_GOOGLE_TIMEOUT_MS;
  let google: typeof import('./google/googleProvider');
  try {
    google = await import('./google/googleProvider');
  } catch (e) {
    return offline(
      container,
      opts,
      `The Google Maps adapter could not be loaded (${String(e)}); showing the offline map.`,
    );
  }
  try {
    const libs = await google.loadGoogleMaps(key, timeoutMs);
    container.replaceChildren();
    const view = google.createGoogleMapView(container, libs, {
      mapType: opts.mapType,
      center: opts.center,
      zoom: opts.zoom,
      mapId: opts.mapId,
    });
    current.set(container, view);
    // A refusal after the map is shown (Google checks the key asynchronously): replace the view.
    stopAuthListener.get(container)?.();
    const stop = google.onAuthFailure(() => {
      stop();
      stopAuthListener.delete(container);
      if (!opts.onReplaced || view !== current.get(container)) return;
      view.destroy();
      void offline(container, opts, AUTH_FAILURE_NOTICE, true).then((r) => opts.onReplaced?.(r));
    });
    stopAuthListener.set(container, stop);
    return libs.key !== key ? { view, notice: KEY_CHANGED_NOTICE, offerReload: true } : { view };
  } catch (e) {
    const err = e as { reason?: string; message?: string };
    if (err.reason === 'auth') return offline(container, opts, AUTH_FAILURE_NOTICE, true);
    const seconds = Math.round(timeoutMs / 100) / 10;
    const notice =
      err.reason === 'timeout'
        ? `Google Maps did not load within ${seconds} s, so the offline map is shown. Your inputs are kept; check the network and apply the map settings again to retry.`
        : `Google Maps could not be loaded, so the offline map is shown. Your inputs are kept. (Reason: ${(err.message ?? String(e)).replace(/\.$/, '')}.)`;
    return offline(container, opts, notice);
  }
}

/** Destroys `previous` (if any) and creates a view with the new settings in the same container. */
export async function switchMapView(
  previous: MapView | null,
  container: HTMLElement,
  opts: MapSettingsInput = {},
): Promise<MapViewResult> {
  previous?.destroy();
  current.delete(container);
  stopAuthListener.get(container)?.();
  stopAuthListener.delete(container);
  return createMapView(container, opts);
}
