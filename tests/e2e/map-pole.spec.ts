/**
 * A ship sailing over the North Pole from 89° N, on both maps: her trail goes up to the pole on her meridian
 * and comes down the far one (180° of longitude away) with no line drawn between the two sides —
 * on the Google adapter (against the stand-in, tests/e2e/support/google-maps-stand-in.js) two
 * Polylines, each on one meridian; on the offline map the trail's points, the gap along the pole
 * left out of the trail canvas.
 */
import { expect, test, type Page } from '@playwright/test';

import { fill, fillHandyShip, nextFrames, openApp, snapshot } from './page-helpers';
import { openWithGoogleStandIn } from './support/google-stand-in-route';

/** The handy ship at 60 kn from 89° N (the form's limit: 111 km short of the pole), heading north, no rudder, at ×100. */
async function startTowardsThePole(page: Page): Promise<void> {
  await fillHandyShip(page);
  await fill(page, 'Ship speed (kn)', 60);
  await fill(page, 'Latitude (°)', 89);
  await fill(page, 'Longitude (°)', 10);
  await fill(page, 'Heading (°)', 0);
  await fill(page, 'Rudder command (°)', 0);
  await page.getByLabel('Time acceleration').selectOption('100');
  await page.getByRole('button', { name: 'Start' }).click();
}

// 3 600 s of simulated time to the pole: about 40 s at ×100, longer on a loaded machine.
test.setTimeout(240_000);

/** Waits until the ship is past the pole and well down the far meridian. */
async function pastThePole(page: Page): Promise<void> {
  await expect
    .poll(
      async () => {
        const s = await snapshot(page).catch(() => null);
        return s ? s.ships[0].latDeg < 89.9 && Math.abs(Math.abs(s.ships[0].lngDeg) - 170) < 1e-6 : false;
      },
      { timeout: 150_000 },
    )
    .toBe(true);
  const s = await snapshot(page);
  expect(s.ships[0].headingDeg).toBeCloseTo(180, 6);
}

test('stand-in Google Maps: over the pole the trail is two Polylines, one on each meridian, none across the map', async ({
  page,
}) => {
  await openWithGoogleStandIn(page, 'pole-stand-in-key');
  await startTowardsThePole(page);
  await pastThePole(page);
  await nextFrames(page, 3);
  const lines = await page.evaluate(() =>
    (window.__googleStandIn?.polylines ?? [])
      .filter((l) => l.getMap())
      .map((l) => {
        const path = (
          l.getPath() as unknown as { getArray(): { lat(): number; lng(): number }[] }
        ).getArray();
        return path.map((p) => [p.lat(), p.lng()]);
      })
      .filter((pts) => pts.length > 0),
  );
  // (wind and current arrows are Polylines too, but there is no environment here)
  expect(lines.length).toBe(2);
  const [up, down] = lines;
  expect(up.at(-1)).toEqual([90, 10]);
  expect(down[0][0]).toBe(90);
  expect(Math.abs(down[0][1] - 10)).toBeCloseTo(180, 9);
  for (const pts of lines)
    for (let i = 1; i < pts.length; i++) expect(Math.abs(pts[i][1] - pts[i - 1][1])).toBeLessThan(1e-6);
});

test('offline map: over the pole the trail goes up one meridian and down the other, the gap not drawn', async ({
  page,
}) => {
  await openApp(page);
  await startTowardsThePole(page);
  await pastThePole(page);
  await nextFrames(page, 3);
  const pts = await page.evaluate(() => window.__mts.map().trailPoints(0));
  const onPole = pts.map((p, i) => (p.lat === 90 ? i : -1)).filter((i) => i >= 0);
  expect(onPole.length).toBe(2);
  expect(onPole[1]).toBe(onPole[0] + 1);
  for (let i = 1; i < pts.length; i++) {
    if (i === onPole[1]) continue; // the gap along the pole: not drawn
    expect(Math.abs(pts[i].lng - pts[i - 1].lng)).toBeLessThan(1e-6);
  }
  // The whole trail is above Mercator's 85.05° limit: drawn, it sits on the world's top edge —
  // a dot at 10° E and one at 170° W, and between them, if the gap along the pole were drawn, a
  // line along the edge. The world at zoom 1 (512 px), centred on (0°, 100° E).
  await page.evaluate(() => window.__mts.map().setView({ lat: 0, lng: 100 }, 1));
  await nextFrames(page, 5);
  const paintedAlongTheEdge = await page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('canvas.mts-trail-canvas')!;
    const map = document.querySelector('#map')!.getBoundingClientRect();
    const box = canvas.getBoundingClientRect();
    const dpr = canvas.width / box.width;
    const topY = map.height / 2 - 256 - (box.top - map.top);
    const xOf = (lng: number) => map.width / 2 + ((lng - 100) / 360) * 512 - (box.left - map.left);
    const ctx = canvas.getContext('2d')!;
    const x0 = Math.round(xOf(40) * dpr);
    const w = Math.round((xOf(160) - xOf(40)) * dpr);
    const data = ctx.getImageData(x0, Math.round((topY - 3) * dpr), w, Math.round(7 * dpr)).data;
    let painted = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) painted++;
    return painted;
  });
  expect(paintedAlongTheEdge).toBe(0);
  await page.locator('#map').screenshot({ path: 'test-results/screens/offline-over-the-pole.png' });
});
