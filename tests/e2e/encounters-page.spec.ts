/**
 * Groundings and starts on land on the page (issue 9.4): the page's encounter monitor runs in a
 * worker with the land-10m coastline (app/traffic/encounterWorker.ts). A ship sailing onto the Dutch coast
 * at Zandvoort grounds on the page about when the CLI says it does (same file, `npm run simulate
 * --events`), and "Pause on alarm" stops the run there; a file with a ship starting on land is
 * refused naming it, with nothing changed; a map click on land says so and moves nothing.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';
import { fastForward, field, openApp, snapshot } from './page-helpers';
import { setView, toPixel, waitForLand } from './map-helpers';
import { holdCoastline, landState } from './support/coastline';
import { loadScenario, writeScenario } from './support/scenarioFile';

const ship = (name: string, latDeg: number, lngDeg: number, headingDeg: number, role = 'own') => ({
  name,
  role,
  model: { type: 'nomoto', kPrime: 1.6, tPrime: 2.2 },
  lengthM: 100,
  breadthM: 16,
  speedKn: 12,
  rudder: { rateDegPerS: 2.3, maxDeg: 35 },
  start: { latDeg, lngDeg, headingDeg },
  rudderCommands: [],
});

/** Own ship ~1 km west of Zandvoort beach (≈ 4.527°E) heading east; a traffic ship at sea, heading west. */
const TO_THE_BEACH = {
  version: 1,
  name: 'Onto the beach at Zandvoort',
  dtS: 0.05,
  ships: [ship('Beacher', 52.37, 4.515, 90), ship('Offing', 52.3, 4.3, 270, 'traffic')],
};

/** The CLI's grounding events of `scenario` (t_s, ship) over `durationS`. */
function cliGroundings(scenario: object, durationS: number): { tS: number; ship: string }[] {
  const { dir, file } = writeScenario(scenario, 'mts-ground-');
  const events = join(dir, 'events.csv');
  execFileSync(
    'npx',
    [
      'tsx',
      'src/cli/simulate.ts',
      file,
      '--out',
      join(dir, 't.csv'),
      '--events',
      events,
      '--duration',
      String(durationS),
    ],
    { encoding: 'utf8' },
  );
  return readFileSync(events, 'utf8')
    .trim()
    .split('\n')
    .slice(1)
    .map((l) => l.split(','))
    .filter((r) => r[1] === 'grounding')
    .map((r) => ({ tS: Number(r[0]), ship: r[2] }));
}

/** m:ss or h:mm:ss → s. */
const seconds = (text: string) => text.split(':').reduce((a, x) => 60 * a + Number(x), 0);

test('a ship sailing onto the coast grounds on the page when the CLI says, and Pause on alarm stops there', async ({
  page,
}, testInfo) => {
  test.setTimeout(180_000);
  const cli = cliGroundings(TO_THE_BEACH, 600);
  expect(cli.map((e) => e.ship)).toEqual(['Beacher']);
  const cliT = cli[0].tS;

  await openApp(page);
  const alarms = page.getByRole('region', { name: 'Alarms', exact: true });
  await loadScenario(page, TO_THE_BEACH, 'beach.json');
  await expect(page.locator('#notice')).toContainText('2 ship(s)');
  await alarms.getByLabel('Pause on alarm').check();
  // the coastline index is built in the worker, off the main thread
  await expect.poll(() => landState(page), { timeout: 60_000 }).toBe('ready');
  await page.getByRole('button', { name: 'Start' }).click();
  // ×10 over the last 40 s before the CLI's grounding: the page's event time is a frame's.
  const early = await fastForward(page, cliT - 40);
  expect(early.tS).toBeLessThan(cliT);
  await expect(alarms.getByRole('listitem').filter({ hasText: 'Grounding' })).toHaveCount(0);

  const item = alarms.getByRole('listitem').filter({ hasText: 'Grounding' });
  await expect(item).toHaveCount(1, { timeout: 100_000 });
  await expect(item).toContainText('Grounding — Beacher');
  await expect(page.getByRole('button', { name: 'Resume' })).toBeVisible();
  await expect(page.locator('#notice')).toContainText('Paused on a grounding: Beacher');
  const pageT = seconds((await item.textContent())!.split(' ')[0]);
  const pausedAt = (await snapshot(page)).tS;
  // The CLI checks every 1 s on whole steps; the page at its first frame ≥ 1 s after the last
  // check (×10: ~0.2 s of simulated time per frame, a few s when the machine is loaded — at ×100
  // a loaded machine's 0.5 s frames made it 50 s), shown to the whole second (floored).
  expect(pageT).toBeGreaterThanOrEqual(Math.floor(cliT) - 1);
  expect(pageT).toBeLessThanOrEqual(cliT + 20);
  expect(pausedAt).toBeGreaterThanOrEqual(pageT);
  testInfo.annotations.push({
    type: 'grounding',
    description: `CLI t = ${cliT} s; page event t = ${pageT} s (shown floored); paused at t = ${pausedAt.toFixed(2)} s`,
  });
  console.log(testInfo.annotations.at(-1)?.description);
  // the traffic ship at sea did not ground
  await expect(alarms.getByRole('listitem').filter({ hasText: 'Offing' })).toHaveCount(0);
});

test('a file with a ship starting on land is refused naming it, nothing changed; a map click on land says so', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openApp(page);
  const lat0 = await field(page, 'Latitude (°)').inputValue();
  const lng0 = await field(page, 'Longitude (°)').inputValue();
  // The coastline index is ready: the file is refused before anything changes (the late path, a
  // load before the index, is the next tests' and load-before-coastline.spec.ts's).
  await expect.poll(() => landState(page), { timeout: 60_000 }).toBe('ready');
  const onLand = {
    ...TO_THE_BEACH,
    name: 'One in the dunes',
    ships: [...TO_THE_BEACH.ships, ship('Dune', 52.37, 4.6, 0, 'traffic')],
  };
  await loadScenario(page, onLand, 'dunes.json');
  const banner = page.locator('#error-banner');
  await expect(banner).toContainText('dunes.json was not loaded', { timeout: 30_000 });
  await expect(banner).toContainText('ships[2] ("Dune"): starts on land at 52.37000°, 4.60000°');
  await expect(banner).toContainText('Nothing was changed.');
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat0);
  expect(await field(page, 'Longitude (°)').inputValue()).toBe(lng0);
  expect(await page.evaluate(() => window.__mts.map().trafficStats().drawn)).toBe(0);

  // The same file without the ship in the dunes loads.
  await loadScenario(page, TO_THE_BEACH, 'beach.json');
  await expect(page.locator('#notice')).toContainText('2 ship(s)');
  const lat1 = await field(page, 'Latitude (°)').inputValue();
  const lng1 = await field(page, 'Longitude (°)').inputValue();

  // A click on land (Zandvoort, inland of the beach) is refused with a message; one at sea moves the start.
  const view = { lat: 52.37, lng: 4.52, zoom: 12 };
  await setView(page, view);
  await waitForLand(page);
  const map = page.locator('#map');
  const box = (await map.boundingBox())!;
  await map.click({ position: toPixel(view, box.width, box.height, 52.372, 4.56) });
  await expect(banner).toContainText('is on land: "Beacher" cannot start there');
  await expect(banner).toContainText('The start is back at');
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat1);
  expect(await field(page, 'Longitude (°)').inputValue()).toBe(lng1);
  await map.click({ position: toPixel(view, box.width, box.height, 52.372, 4.48) });
  await expect.poll(async () => Number(await field(page, 'Longitude (°)').inputValue())).toBeCloseTo(4.48, 2);
});

test("the file's encounters thresholds are the page's: tcpaAlarmS 300 raises the head-on alarm at TCPA 5 min, not at once", async ({
  page,
}) => {
  test.setTimeout(150_000);
  // 6 km apart on reciprocal courses, 500 m to the side, 12 kn each: CPA 500 m, TCPA(0) ≈ 486 s.
  // With the default 12 min the alarm would fire at t = 0; with 300 s it fires at t ≈ 186 s.
  const east = 0.027 / Math.cos((15 * Math.PI) / 180);
  const file = {
    version: 1,
    name: 'Head-on, short TCPA alarm',
    dtS: 0.05,
    encounters: { tcpaAlarmS: 300 },
    ships: [ship('Own ship', 15.0, 88.0, 90), ship('Meeter', 15.0045, 88.0 + 2 * east, 270, 'traffic')],
  };
  await openApp(page);
  await loadScenario(page, file, 'short-tcpa.json');
  await expect(page.locator('#notice')).toContainText('2 ship(s)');
  await page.getByRole('button', { name: 'Start' }).click();
  const alarms = page.getByRole('region', { name: 'Alarms', exact: true });
  const item = alarms.getByRole('listitem').filter({ hasText: 'CPA alarm' });
  // ×10 from 40 s before the alarm is due: the page's event time is a frame's.
  expect((await fastForward(page, 146)).tS).toBeLessThan(180);
  await expect(item).toHaveCount(0);
  await expect(item).toHaveCount(1, { timeout: 100_000 });
  const text = (await item.textContent())!;
  const tS = seconds(text.split(' ')[0]);
  const tcpaMin = Number(/in ([\d.]+) min/.exec(text)?.[1]);
  expect(tS).toBeGreaterThan(180);
  expect(tS).toBeLessThan(200);
  expect(tcpaMin).toBeLessThanOrEqual(5.0);
  expect(tcpaMin).toBeGreaterThan(4.5);
});

test('a load never waits for the coastline index: it applies at once, and is undone naming the ship when the index finds a start on land', async ({
  page,
}) => {
  test.setTimeout(90_000);
  const release = await holdCoastline(page);
  await openApp(page);
  const lat0 = await field(page, 'Latitude (°)').inputValue();
  const dunes = {
    ...TO_THE_BEACH,
    name: 'One in the dunes',
    ships: [...TO_THE_BEACH.ships, ship('Dune', 52.37, 4.6, 0, 'traffic')],
  };
  await loadScenario(page, dunes, 'dunes.json');
  // loaded at once, the index still being built
  await expect(page.locator('#notice')).toContainText('Loaded "One in the dunes": 3 ship(s)', {
    timeout: 5_000,
  });
  expect(await landState(page)).toBe('loading');
  expect(await field(page, 'Latitude (°)').inputValue()).toBe('52.37');
  release();
  const banner = page.locator('#error-banner');
  await expect(banner).toContainText('dunes.json was refused', { timeout: 60_000 });
  await expect(banner).toContainText('ships[2] ("Dune"): starts on land at 52.37000°, 4.60000°');
  await expect(banner).toContainText(
    'Found once the coastline was ready: the page is back to before the load.',
  );
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat0);
  await expect.poll(() => page.evaluate(() => window.__mts.map().trafficStats().drawn)).toBe(0);
});

test('a map click moves the start at once, before the coastline index is ready; on land it goes back, saying so', async ({
  page,
}) => {
  test.setTimeout(90_000);
  const release = await holdCoastline(page);
  await openApp(page);
  const lat0 = await field(page, 'Latitude (°)').inputValue();
  const lng0 = await field(page, 'Longitude (°)').inputValue();
  const view = { lat: 52.37, lng: 4.52, zoom: 12 };
  await setView(page, view);
  const map = page.locator('#map');
  const box = (await map.boundingBox())!;
  await map.click({ position: toPixel(view, box.width, box.height, 52.372, 4.56) });
  // at once, the index still being built
  await expect
    .poll(async () => Number(await field(page, 'Longitude (°)').inputValue()), { timeout: 2_000 })
    .toBeCloseTo(4.56, 2);
  expect(await landState(page)).toBe('loading');
  release();
  const banner = page.locator('#error-banner');
  await expect(banner).toContainText('is on land: "Own ship" cannot start there', { timeout: 60_000 });
  await expect(banner).toContainText(`The start is back at ${lat0}°, ${lng0}°.`);
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat0);
  expect(await field(page, 'Longitude (°)').inputValue()).toBe(lng0);
});

test('the encounter worker dying loses nothing: pending land checks answer, a notice says so, the checks go on here', async ({
  page,
}) => {
  test.setTimeout(90_000);
  // A worker that never answers a check and dies at its first land question.
  await page.context().route('**/encounterWorker*.js', (route) =>
    route.fulfill({
      contentType: 'text/javascript',
      body: "self.onmessage = (e) => { if (e.data.type === 'startsOnLand') throw new Error('worker died on purpose'); };",
    }),
  );
  await openApp(page);
  await loadScenario(page, TO_THE_BEACH, 'beach.json');
  // the load's land question killed the worker: the load went on all the same, saying so
  await expect(page.locator('#notice')).toContainText('2 ship(s)');
  await expect(page.locator('#notice')).toContainText('Starts on land were not checked');
  await expect(page.locator('#error-banner')).toContainText("The encounter monitor's worker stopped");
  expect(await landState(page)).toBe('failed');
  // checks go on (main-thread fallback) while the run goes
  await page.getByRole('button', { name: 'Start' }).click();
  await expect
    .poll(() => page.evaluate(() => window.__mts?.traffic.encounterStats().checks ?? 0))
    .toBeGreaterThan(2);
  // a later load is not held up by the dead worker
  await page.getByRole('button', { name: 'Pause' }).click();
  await loadScenario(page, { ...TO_THE_BEACH, name: 'Again' }, 'again.json');
  await expect(page.locator('#notice')).toContainText('Loaded "Again"');
  await expect(page.locator('#notice')).toContainText('Starts on land were not checked');
});

test("generated traffic near the coast is the CLI's: same seed, same ships on water (the page generates with the coastline)", async ({
  page,
}, testInfo) => {
  test.setTimeout(120_000);
  // A lane along the beach at Zandvoort: without the coastline 37 of its 40 ships start elsewhere.
  const alongTheCoast = {
    version: 1,
    name: 'Along the Dutch coast',
    dtS: 0.05,
    traffic: {
      seed: 7,
      count: 40,
      lane: { from: { latDeg: 52.3, lngDeg: 4.45 }, to: { latDeg: 52.45, lngDeg: 4.55 }, widthM: 6000 },
      speedKn: { min: 8, max: 12 },
      lengthM: { min: 80, max: 150 },
    },
    ships: [ship('Own', 52.37, 4.4, 0)],
  };
  const { dir, file } = writeScenario(alongTheCoast, 'mts-gen-');
  const cliCsv = join(dir, 't.csv');
  execFileSync('npx', ['tsx', 'src/cli/simulate.ts', file, '--out', cliCsv, '--duration', '1'], {
    encoding: 'utf8',
  });
  const atStart = (csv: string) => csv.split('\n').filter((l) => l.startsWith('0.000,'));
  const cli = atStart(readFileSync(cliCsv, 'utf8'));
  expect(cli).toHaveLength(41);

  await openApp(page);
  await expect.poll(() => landState(page), { timeout: 60_000 }).toBe('ready');
  await loadScenario(page, alongTheCoast, 'coast.json');
  await expect(page.locator('#notice')).toContainText('Loaded "Along the Dutch coast"');
  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByRole('button', { name: 'Pause' }).click();
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export track CSV' }).click();
  const out = testInfo.outputPath('coast-track.csv');
  await (await download).saveAs(out);
  expect(atStart(readFileSync(out, 'utf8'))).toEqual(cli);
});
