/**
 * The page at traffic scale (issue 9.5), in real Chromium on the offline map (and the Google
 * adapter against its stand-in): a 200-ship scenario loads and the map fits it; the Traffic
 * table is virtualised (aria-rowcount = ships + 1, a handful of rows in the DOM) and sorts by any
 * column; a ship is selected from the table and from the map (a hit test on the traffic canvas);
 * an alarm appears in Alarms, pauses the run when asked, and "Show" centres the map on it.
 * Screenshots go to test-results/screens/ for a person to look at.
 */
import { expect, test, type Page } from '@playwright/test';

import { openApp } from './page-helpers';
import { loadScenario } from '../../src/io/scenario';
import { generatedShips } from '../../src/io/trafficScenario';
import { openWithGoogleStandIn } from './support/google-stand-in-route';
import { loadScenario as pickScenario } from './support/scenarioFile';
import { trafficScenario } from './traffic-scenario';

const SCREENS = 'test-results/screens';

interface MapHandle {
  shipScreenPoint(i: number): { x: number; y: number } | null;
  trafficStats(): { drawn: number; hulls: number; symbols: number; events: number };
  setView(c: { lat: number; lng: number }, z: number): void;
}
const mapCall = <T>(page: Page, fn: string, ...args: unknown[]) =>
  page.evaluate(
    ([f, a]) => {
      const m = (
        window as unknown as { __mts: { map(): Record<string, (...x: unknown[]) => unknown> } }
      ).__mts.map();
      return m[f as string](...(a as unknown[]));
    },
    [fn, args] as const,
  ) as Promise<T>;

/** Picks `scenario` in the Load scenario input, as traffic.json. */
const loadScenarioFile = (page: Page, scenario: object) => pickScenario(page, scenario, 'traffic.json');

const traffic = (page: Page) => page.getByRole('region', { name: 'Traffic', exact: true });
const alarms = (page: Page) => page.getByRole('region', { name: 'Alarms', exact: true });
const grid = (page: Page) => traffic(page).getByRole('grid');

/**
 * Every queued ship's drawn screen point lies inside the map element (before Start the own ship,
 * index 0, is the Start marker; the others are drawn on the traffic canvas).
 */
async function allShipsInView(page: Page, n: number): Promise<boolean> {
  const box = (await page.locator('#map').boundingBox())!;
  const pts = await page.evaluate((count) => {
    const m = (window as unknown as { __mts: { map(): MapHandle } }).__mts.map();
    return Array.from({ length: count - 1 }, (_, i) => m.shipScreenPoint(i + 1));
  }, n);
  return pts.every((p) => p !== null && p.x >= 0 && p.y >= 0 && p.x <= box.width && p.y <= box.height);
}

/** The texts of one column over the rows in the DOM, in screen order. */
async function columnTexts(page: Page, col: number): Promise<string[]> {
  return page.evaluate((c) => {
    const rows = [
      ...document.querySelectorAll<HTMLElement>('[aria-label="Traffic"] .traffic-scroll [role=row]'),
    ]
      .filter((r) => !r.hidden)
      .sort((a, b) => Number(a.getAttribute('aria-rowindex')) - Number(b.getAttribute('aria-rowindex')));
    return rows.map((r) => r.children[c].textContent ?? '');
  }, col);
}

const asNumbers = (xs: string[]) => xs.filter((x) => x !== '—').map(Number);
const isSorted = (xs: number[], dir: 1 | -1) => xs.every((x, i) => i === 0 || dir * (x - xs[i - 1]) >= 0);

test('200 ships: the map fits, the Traffic table sorts and selects, an alarm pauses and Show centres the map', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openApp(page);
  await loadScenarioFile(page, trafficScenario({ count: 200 }));
  await expect(page.locator('#notice')).toContainText('200 ship(s)');

  // The map fits all 200 ships (the queued 199 drawn at their starts before Start).
  await expect.poll(() => mapCall<{ drawn: number }>(page, 'trafficStats').then((s) => s.drawn)).toBe(199);
  await expect.poll(() => allShipsInView(page, 200)).toBe(true);
  // The queue is one line, not 199 "Remove" buttons.
  await expect(page.getByRole('button', { name: /^Remove / })).toHaveCount(0);

  // Virtualised table: ships + header rows announced, only the rows in view exist.
  await expect(grid(page)).toHaveAttribute('aria-rowcount', '201');
  const domRows = await traffic(page).locator('.traffic-scroll [role=row]:not([hidden])').count();
  expect(domRows).toBeGreaterThan(5);
  expect(domRows).toBeLessThan(25);
  await page.screenshot({ path: `${SCREENS}/traffic-200-loaded.png` });

  // Sorting: SOG ascending, then descending; Name in natural order.
  const sog = traffic(page).getByRole('columnheader', { name: 'SOG (kn)' });
  await sog.getByRole('button').click();
  await expect(sog).toHaveAttribute('aria-sort', 'ascending');
  await expect(traffic(page).getByRole('columnheader', { name: 'Name' })).toHaveAttribute(
    'aria-sort',
    'none',
  );
  expect(isSorted(asNumbers(await columnTexts(page, 2)), 1)).toBe(true);
  await sog.getByRole('button').click();
  await expect(sog).toHaveAttribute('aria-sort', 'descending');
  const desc = asNumbers(await columnTexts(page, 2));
  expect(isSorted(desc, -1)).toBe(true);
  expect(desc[0]).toBeGreaterThan(desc.at(-1)!);

  // Pause on alarm, then Start: the oncoming ship raises a CPA alarm at once and the run pauses.
  await alarms(page).getByLabel('Pause on alarm').check();
  await page.getByRole('button', { name: 'Start' }).click();
  const firstAlarm = alarms(page).getByRole('listitem').filter({ hasText: 'Own ship / Oncoming' });
  await expect(firstAlarm).toContainText('CPA alarm (head on)');
  // 0.1 NM abeam on reciprocal courses at 12 kn each: CPA 0.10 NM in 3.75 min (closed form).
  await expect(firstAlarm).toContainText(/CPA 0\.10 NM in 3\.[78] min/);
  await expect(page.getByRole('button', { name: 'Resume' })).toBeVisible();

  // Select from the table: sort by CPA, pick the closest traffic ship's row.
  await traffic(page).getByRole('columnheader', { name: 'CPA (NM)' }).getByRole('button').click();
  const row = traffic(page).locator('.traffic-scroll [role=row][aria-rowindex="2"]');
  const rowName = (await row.locator('[role=gridcell]').first().textContent())!;
  await row.click();
  await expect(row).toHaveAttribute('aria-selected', 'true');
  const selectedPanel = page.getByRole('region', { name: 'Selected ships' });
  await expect(selectedPanel.getByRole('columnheader', { name: rowName })).toBeVisible();

  // Select from the map: click on a ship drawn on the canvas (hit test), Ctrl to add it.
  const target = await page.evaluate(() => {
    const m = (window as unknown as { __mts: { map(): MapHandle } }).__mts.map();
    const snap = (
      window as unknown as { __mts: { snapshot(): { ships: { index: number; name: string }[] } } }
    ).__mts.snapshot()!;
    // A ship with no other within 20 px, away from the map's edges.
    const pts = snap.ships.map((s) => ({ s, p: m.shipScreenPoint(s.index)! }));
    const ok = pts.find(
      ({ s, p }) =>
        s.index > 1 &&
        p.x > 60 &&
        p.y > 60 &&
        p.x < 500 &&
        p.y < 400 &&
        pts.every((q) => q.s === s || Math.hypot(q.p.x - p.x, q.p.y - p.y) > 20),
    )!;
    return { index: ok.s.index, name: ok.s.name, x: ok.p.x, y: ok.p.y };
  });
  await page.locator('#map').click({ position: { x: target.x, y: target.y }, modifiers: ['Control'] });
  await expect.poll(() => page.evaluate(() => window.__mts.traffic.selected())).toContain(target.index);
  await expect(selectedPanel.getByRole('columnheader', { name: target.name })).toBeVisible();
  await page.screenshot({ path: `${SCREENS}/traffic-200-selected-alarm.png` });

  // "Show" centres the map on the alarm: where the own ship was at the alarm (paused there).
  await setViewAway(page);
  await firstAlarm.getByRole('button', { name: 'Show' }).click();
  const box = (await page.locator('#map').boundingBox())!;
  await expect
    .poll(async () => {
      const a = await mapCall<{ x: number; y: number }>(page, 'shipScreenPoint', 0);
      return Math.hypot(a.x - box.width / 2, a.y - box.height / 2);
    })
    .toBeLessThan(3);
  expect((await mapCall<{ events: number }>(page, 'trafficStats')).events).toBeGreaterThan(0);
  await page.locator('#map').screenshot({ path: `${SCREENS}/traffic-alarm-shown.png` });

  // Zoomed in, the traffic is drawn as hulls to scale.
  const own = await page.evaluate(() => window.__mts.snapshot()!.ships[0]);
  await page.evaluate((s) => window.__mts.map().setView({ lat: s.latDeg, lng: s.lngDeg + 0.006 }, 15), own);
  await expect
    .poll(() => mapCall<{ hulls: number }>(page, 'trafficStats').then((s) => s.hulls))
    .toBeGreaterThan(0);
  await page.locator('#map').screenshot({ path: `${SCREENS}/traffic-hulls-zoomed.png` });
});

/** Moves the view off the traffic so "Show" has to move it back. */
async function setViewAway(page: Page): Promise<void> {
  await page.evaluate(() => window.__mts.map().setView({ lat: 2.5, lng: 105.5 }, 11));
}

test('5 000 ships: the table keeps a handful of rows in the DOM and scrolls to the last ship', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openApp(page);
  await loadScenarioFile(page, trafficScenario({ count: 5000, seed: 3 }));
  await expect(page.locator('#notice')).toContainText('5000 ship(s)', { timeout: 30_000 });
  await expect(grid(page)).toHaveAttribute('aria-rowcount', '5001');
  const scroll = traffic(page).locator('.traffic-scroll');
  await scroll.evaluate((el) => (el.scrollTop = el.scrollHeight));
  await expect(traffic(page).locator('[role=row][aria-rowindex="5001"]')).toBeVisible();
  const n = await traffic(page).locator('.traffic-scroll [role=row]:not([hidden])').count();
  expect(n).toBeLessThan(25);
  await expect.poll(() => mapCall<{ drawn: number }>(page, 'trafficStats').then((s) => s.drawn)).toBe(4999);
  await page.screenshot({ path: `${SCREENS}/traffic-5000-loaded.png` });
});

test('Google Maps (stand-in): traffic on one OverlayView canvas, fitted across the antimeridian, a click selects', async ({
  page,
}) => {
  await openWithGoogleStandIn(page, 'stand-in-key');
  await loadScenarioFile(
    page,
    trafficScenario({
      count: 40,
      // South of Fiji: open water across 180° (every start on water)
      area: { south: -22.5, west: 179.4, north: -21.5, east: -179.4 },
      own: { latDeg: -22, lngDeg: 179.9 },
    }),
  );
  await expect(page.locator('#notice')).toContainText('40 ship(s)');
  await expect.poll(() => mapCall<{ drawn: number }>(page, 'trafficStats').then((s) => s.drawn)).toBe(39);
  await expect.poll(() => allShipsInView(page, 40)).toBe(true);
  const view = await page.evaluate(() => {
    const m = (
      window as unknown as {
        __googleStandIn: {
          maps: { _zoom: number; _center: { lng(): number } }[];
          overlayViews: unknown[];
          polygons: { getMap(): unknown }[];
        };
      }
    ).__googleStandIn;
    return {
      zoom: m.maps.at(-1)!._zoom,
      lng: m.maps.at(-1)!._center.lng(),
      overlays: m.overlayViews.length,
      polygons: m.polygons.filter((p) => p.getMap()).length,
    };
  });
  // Fitted to ~1.2° of longitude across 180°, not to the whole world.
  expect(view.zoom).toBeGreaterThanOrEqual(7);
  expect(Math.abs(Math.abs(view.lng) - 180)).toBeLessThan(0.5);
  expect(view.overlays).toBe(1);
  expect(view.polygons).toBeLessThanOrEqual(2); // only the own ship has a polygon outline
  const p = await mapCall<{ x: number; y: number }>(page, 'shipScreenPoint', 5);
  await page.locator('#map').click({ position: { x: p.x, y: p.y } });
  await expect.poll(() => page.evaluate(() => window.__mts.traffic.selected())).toEqual([5]);
  await page.locator('#map').screenshot({ path: `${SCREENS}/traffic-google-stand-in.png` });
});

test('Generate traffic: 200 ships from a seed, the map fits them, the same seed gives the same ships', async ({
  page,
}) => {
  await openApp(page);
  await page.locator('summary', { hasText: 'Generate traffic' }).click();
  const gen = page.locator('.generate-form');
  await gen.getByLabel('Seed').fill('1');
  await gen.getByLabel('Ships').fill('200');
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect(page.locator('#notice')).toContainText('Generated 200 ships (seed 1)');
  // The own ship and the 200 generated ones, plus the header row.
  await expect(grid(page)).toHaveAttribute('aria-rowcount', '202');
  await expect.poll(() => allShipsInView(page, 201)).toBe(true);
  // Same seed, same ships: the table (sorted by name) reads the same after generating again.
  const rowsNow = async () => [
    await columnTexts(page, 0),
    await columnTexts(page, 2),
    await columnTexts(page, 3),
    await columnTexts(page, 4),
  ];
  // CPA comes from the encounter worker's preview check: wait for its answer before reading.
  await expect.poll(async () => (await columnTexts(page, 4)).some((t) => t !== '—')).toBe(true);
  const first = await rowsNow();
  expect(first[0].length).toBeGreaterThan(5);
  await page.screenshot({ path: `${SCREENS}/traffic-generated-200.png` });
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect.poll(() => mapCall<{ drawn: number }>(page, 'trafficStats').then((s) => s.drawn)).toBe(200);
  await expect.poll(rowsNow).toEqual(first);
  await gen.getByLabel('Seed').fill('2');
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect(page.locator('#notice')).toContainText('(seed 2)');
  await expect.poll(rowsNow).not.toEqual(first);
  // The traffic sails on its routes: Start, and the table's SOG/COG come from the running world.
  await page.getByRole('button', { name: 'Start' }).click();
  await expect.poll(() => page.evaluate(() => window.__mts.snapshot()?.ships.length ?? 0)).toBe(201);
});

test('Generate traffic along a lane: the file’s "traffic": { "lane": … } terms, the same ships as the file gives', async ({
  page,
}) => {
  await openApp(page);
  await page.locator('summary', { hasText: 'Generate traffic' }).click();
  const gen = page.locator('.generate-form');
  await gen.getByLabel('Region').selectOption('lane');
  await expect(gen.getByLabel('South (°)')).toBeHidden();
  await gen.getByLabel('Seed').fill('3');
  await gen.getByLabel('Ships').fill('150');
  // A thousands separator is refused, naming the field, not read as 3.
  await gen.getByLabel('Lane width (m)').fill('3,000');
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect(gen.getByRole('alert')).toContainText('Lane width (m): must be a number (got "3,000")');
  const lane = { from: { latDeg: 1.2, lngDeg: 103.6 }, to: { latDeg: 1.22, lngDeg: 104.05 }, widthM: 3000 };
  await gen.getByLabel('From latitude (°)').fill(String(lane.from.latDeg));
  await gen.getByLabel('From longitude (°)').fill(String(lane.from.lngDeg));
  await gen.getByLabel('To latitude (°)').fill(String(lane.to.latDeg));
  await gen.getByLabel('To longitude (°)').fill(String(lane.to.lngDeg));
  await gen.getByLabel('Lane width (m)').fill(String(lane.widthM));
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect(page.locator('#notice')).toContainText('Generated 150 ships (seed 3)');
  await expect(gen.locator('.field-error')).toHaveText('');
  await expect(grid(page)).toHaveAttribute('aria-rowcount', '152');
  await expect.poll(() => allShipsInView(page, 151)).toBe(true);
  await page.screenshot({ path: `${SCREENS}/traffic-generated-lane.png` });

  // The page's ships are the ones the scenario file's "traffic": { "lane": … } expands into.
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save scenario' }).click();
  const saved = JSON.parse(
    await (await download).createReadStream().then(async (s) => {
      const chunks: Buffer[] = [];
      for await (const c of s) chunks.push(c as Buffer);
      return Buffer.concat(chunks).toString('utf8');
    }),
  );
  const own = saved.ships[0];
  const file = loadScenario(
    JSON.stringify({ version: 1, ships: [own], traffic: { seed: 3, count: 150, lane } }),
  );
  const expected = generatedShips(file);
  expect(saved.ships).toHaveLength(151);
  // To 1e-9° (≈ 0.1 mm), not bit for bit: Chromium's and Node's Math.sin/cos/atan2 differ in the
  // last bit here (seen: −92.54213958862755 vs …53), so the page's ships and the CLI's agree to
  // about 1e-16 relative.
  type Point = { latDeg: number; lngDeg: number; headingDeg?: number };
  const close = (a: Point, b: Point) =>
    Math.abs(a.latDeg - b.latDeg) < 1e-9 &&
    Math.abs(a.lngDeg - b.lngDeg) < 1e-9 &&
    Math.abs((a.headingDeg ?? 0) - (b.headingDeg ?? 0)) < 1e-9;
  const pageShips = saved.ships.slice(1) as {
    name: string;
    start: Point;
    autopilot: { waypoints: Point[] };
  }[];
  pageShips.forEach((s, i) => {
    const e = expected[i] as unknown as { name: string; start: Point; autopilot: { waypoints: Point[] } };
    expect(s.name).toBe(e.name);
    expect(close(s.start, e.start), `${s.name} start`).toBe(true);
    expect(s.autopilot.waypoints).toHaveLength(e.autopilot.waypoints.length);
    s.autopilot.waypoints.forEach((w, j) =>
      expect(close(w, e.autopilot.waypoints[j]), `${s.name} WP${j + 1}`).toBe(true),
    );
  });
  // Along the lane (bearing ≈ 87.5°), both ways, within its half-width of the axis.
  const headings = expected.map((s) => ((s.start.headingDeg % 360) + 360) % 360);
  expect(headings.some((h) => Math.abs(h - 87.5) < 3)).toBe(true);
  expect(headings.some((h) => Math.abs(h - 267.5) < 3)).toBe(true);
  expect(headings.every((h) => Math.abs(h - 87.5) < 3 || Math.abs(h - 267.5) < 3)).toBe(true);

  // One way: every ship from the first end to the other.
  await gen.getByLabel('One way').check();
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect
    .poll(() => page.evaluate(() => document.querySelector('#notice')?.textContent ?? ''))
    .toContain('Generated 150 ships (seed 3)');
  await page.getByRole('button', { name: 'Start' }).click();
  await expect.poll(() => page.evaluate(() => window.__mts.snapshot()?.ships.length ?? 0)).toBe(151);
  const cogs = await page.evaluate(() =>
    window.__mts
      .snapshot()!
      .ships.slice(1)
      .map((s) => s.headingDeg),
  );
  expect(cogs.every((h) => Math.abs(h - 87.5) < 5)).toBe(true);
});
