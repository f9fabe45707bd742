/**
 * Routes for the Google Maps script in the e2e tests. These machines cannot reach Google, so:
 * - `serveGoogleStandIn` answers https://maps.googleapis.com/** with google-maps-stand-in.js, a
 *   STAND-IN implementing the documented google.maps surface our adapter uses — not Google;
 * - `failGoogle` aborts the request (as with no network: the loader rejects at once);
 * - `hangGoogle` never answers (a stalled network: the app must give up after 5 s).
 */
import { expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const STAND_IN = readFileSync(fileURLToPath(new URL('./google-maps-stand-in.js', import.meta.url)), 'utf8');
export const GOOGLE_SCRIPT = 'https://maps.googleapis.com/**';

export async function serveGoogleStandIn(page: Page): Promise<void> {
  await page.route(GOOGLE_SCRIPT, (route) =>
    route.fulfill({ status: 200, contentType: 'text/javascript; charset=utf-8', body: STAND_IN }),
  );
}

export async function failGoogle(page: Page): Promise<void> {
  await page.route(GOOGLE_SCRIPT, (route) => route.abort('internetdisconnected'));
}

export async function hangGoogle(page: Page): Promise<void> {
  await page.route(GOOGLE_SCRIPT, () => new Promise<void>(() => {}));
}

/** Puts a key in localStorage before the page loads, as the settings panel would have. */
export async function presetApiKey(page: Page, key: string): Promise<void> {
  await page.addInitScript((k) => localStorage.setItem('mts.googleMapsApiKey', k), key);
}

/** Opens the app with `key` saved and the stand-in served, and waits until the Google (stand-in) map is up. */
export async function openWithGoogleStandIn(page: Page, key: string): Promise<void> {
  await serveGoogleStandIn(page);
  await presetApiKey(page, key);
  await page.goto('/');
  await expect(page.locator('#map[data-mts-provider="google"]')).toHaveCount(1);
}

/** What the stand-in records in window.__googleStandIn (see google-maps-stand-in.js). */
export interface StandInLatLng {
  lat(): number;
  lng(): number;
}
export interface StandInMap {
  mapTypeId: string;
  options: Record<string, unknown>;
  getCenter(): StandInLatLng;
  getZoom(): number;
  _fromContainer(x: number, y: number): StandInLatLng;
  _toContainer(p: StandInLatLng): { x: number; y: number };
  _root: HTMLElement;
}
export interface StandInOverlay {
  getPath(): { getLength(): number };
  getMap(): unknown;
}
export interface StandIn {
  key: string | null;
  v: string | null;
  requestedLibraries: string[];
  importedLibraries: string[];
  authFailureCalls: number;
  warnings: string[];
  maps: StandInMap[];
  polylines: StandInOverlay[];
  polygons: StandInOverlay[];
  markers: { map: unknown; title: string }[];
  classicMarkers: { getMap(): unknown; title: string }[];
  calls: Record<
    'computeOffset' | 'computeDistanceBetween' | 'computeHeading' | 'panTo' | 'moveCamera' | 'setCenter',
    number
  >;
}
declare global {
  interface Window {
    __googleStandIn?: StandIn;
  }
}
