/** Entry point of the Google provider, loaded on demand by provider.ts (one chunk with the loader). */
import type { InspectableMapView } from '../mapView';
import { GoogleMapView, type GoogleMapOptions } from './googleMapView';
import type { GoogleLibraries } from './googleLoader';

export { loadGoogleMaps, onAuthFailure, GoogleLoadError } from './googleLoader';

export function createGoogleMapView(
  container: HTMLElement,
  libs: GoogleLibraries,
  opts: GoogleMapOptions,
): InspectableMapView {
  return new GoogleMapView(container, libs, opts);
}
