/**
 * A file loaded before the coastline index is ready (held back here, as on a slow machine) ends
 * as the CLI would have it: a file the CLI refuses for a start on land is undone when the index
 * comes — also when Start was pressed meanwhile (the run started from it is stopped, and the run
 * the load had replaced is one Undo away again); a file the CLI accepts runs all its ships,
 * whether the index comes before Start or after it.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { field, openApp } from './page-helpers';
import { holdCoastline, landState } from './support/coastline';
import { loadScenario, writeScenario } from './support/scenarioFile';

const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));
const own = { ...example.ships[0], name: 'Own' }; // 22.2°N 91.8°E: water
/** Own ship at `ownLatDeg`, 91.8°E, a second `dLngDeg` east of 22.2°N 91.8°E (+0.02: land; −0.02: water). */
const twoShips = (name: string, dLngDeg: number, ownLatDeg = own.start.latDeg) => ({
  ...example,
  name,
  ships: [
    { ...own, start: { ...own.start, latDeg: ownLatDeg } },
    { ...own, name: 'Other', start: { ...own.start, lngDeg: own.start.lngDeg + dLngDeg } },
  ],
});
// its own ship a little north of the form's default start (22.2°N), so an undo shows in the form
const ON_LAND = twoShips('Second ship on land', 0.02, 22.22);
const ON_WATER = twoShips('Both on water', -0.02);
/** What the CLI and the page say of ON_LAND's second ship. */
const OTHER_ON_LAND = 'ships[1] ("Other"): starts on land at 22.20000°, 91.82000°';

/** The CLI's verdict on `scenario`: its exit code and stderr. */
function cli(scenario: object): { code: number; stderr: string } {
  const { dir, file } = writeScenario({ ...scenario, durationS: 1 }, 'mts-late-');
  try {
    execFileSync('npx', ['tsx', 'src/cli/simulate.ts', file, '--out', join(dir, 't.csv')], {
      encoding: 'utf8',
      stdio: 'pipe',
    });
    return { code: 0, stderr: '' };
  } catch (e) {
    const err = e as { status: number; stderr: string };
    return { code: err.status, stderr: err.stderr };
  }
}

/** Opens the app with the coastline held back (the land index 'loading'); returns its release. */
async function openHeld(page: Page, timeoutMs = 90_000): Promise<() => void> {
  test.setTimeout(timeoutMs);
  const release = await holdCoastline(page);
  await openApp(page);
  return release;
}

/** Loads ON_LAND (applied at once, the index still loading). */
async function loadOnLand(page: Page): Promise<void> {
  await loadScenario(page, ON_LAND, 'land.json');
  await expect(page.locator('#notice')).toContainText('Loaded "Second ship on land": 2 ship(s)');
}

/** Generates 200 ships with seed 1 in the form's default area. */
async function generateTraffic(page: Page): Promise<void> {
  await page.locator('summary', { hasText: 'Generate traffic' }).click();
  const gen = page.locator('.generate-form');
  await gen.getByLabel('Seed').fill('1');
  await gen.getByLabel('Ships').fill('200');
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect(page.locator('#notice')).toContainText('Generated 200 ships (seed 1). Press Start.');
}

const shipNames = (page: Page) =>
  page.evaluate(() => window.__mts.snapshot()?.ships.map((s) => s.name) ?? null);
const start = (page: Page) => page.getByRole('button', { name: 'Start', exact: true }).click();

test('the fixtures: the CLI refuses the second ship on land and accepts it on water', () => {
  const refused = cli(ON_LAND);
  expect(refused.code).toBe(2);
  expect(refused.stderr).toContain(OTHER_ON_LAND);
  expect(cli(ON_WATER)).toEqual({ code: 0, stderr: '' });
});

test('a file refused for land, loaded and started before the index is ready: the run is stopped and the load undone, the run it replaced one Undo away', async ({
  page,
}) => {
  const release = await openHeld(page);
  const lat0 = await field(page, 'Latitude (°)').inputValue();
  expect(lat0).not.toBe('22.22');
  // a run of the form's own ship, then the file loaded over it (that run is kept for Undo)
  await start(page);
  await page.waitForFunction(() => (window.__mts.snapshot()?.tS ?? 0) >= 2);
  await loadOnLand(page);
  await expect(page.getByText('Load scenario: your run at t =')).toBeVisible();
  expect(await landState(page)).toBe('loading');
  // Start before the index: the file's two ships sail
  await start(page);
  await expect.poll(() => shipNames(page)).toEqual(['Own', 'Other']);
  release();
  const banner = page.locator('#error-banner');
  await expect(banner).toContainText(`land.json was refused — ${OTHER_ON_LAND}`, { timeout: 60_000 });
  await expect(banner).toContainText(
    'Found once the coastline was ready: the run started from it is stopped; the page is back to before the load (Undo brings back the run it replaced).',
  );
  await expect(banner).not.toContainText('Nothing was changed');
  expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
  expect(await shipNames(page)).toBeNull();
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat0);
  await expect(page.getByText('Other: K′ 1.4')).toHaveCount(0); // the queue is empty again
  // the run the load had replaced is back on offer
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator('#notice')).toContainText('Your run is back at t =');
  expect((await shipNames(page))?.length).toBe(1);
});

test('a file refused for land, started and Reset before the index is ready: its run is not offered back by Undo', async ({
  page,
}) => {
  const release = await openHeld(page);
  await loadOnLand(page);
  await start(page);
  await expect.poll(() => shipNames(page)).toEqual(['Own', 'Other']);
  await page.waitForFunction(() => (window.__mts.snapshot()?.tS ?? 0) >= 1);
  await page.getByRole('button', { name: 'Reset' }).click();
  const undoBar = page.locator('.undo-bar');
  await expect(undoBar).toContainText('Reset: your run at t =');
  expect(await landState(page)).toBe('loading');
  release();
  await expect(page.locator('#error-banner')).toContainText(`land.json was refused — ${OTHER_ON_LAND}`, {
    timeout: 60_000,
  });
  await expect(page.locator('#error-banner')).toContainText('the page is back to before the load.');
  // the run of the refused file (a ship on land) is no longer one Undo away
  await expect(undoBar).toBeHidden();
  expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
  expect(await shipNames(page)).toBeNull();
});

test('a file refused for land, started and the page reloaded before the index is ready: the restored run is checked and stopped', async ({
  page,
}) => {
  const release = await openHeld(page);
  await loadOnLand(page);
  await start(page);
  // the page saves the run every 2 s (IndexedDB, or localStorage): wait for one saved after Start
  await page.waitForFunction(() => {
    const s = window.__mts.sessionSave();
    return (s.writtenStepCount ?? 0) > 0 || (localStorage.getItem(s.localKey) ?? '').includes('"Other"');
  });
  await page.reload(); // the coastline is still held: the restored run comes back unchecked
  await expect(page.locator('#notice')).toContainText('Restored your run at t =');
  expect(await shipNames(page)).toEqual(['Own', 'Other']);
  expect(await landState(page)).toBe('loading');
  release();
  await expect(page.locator('#error-banner')).toContainText(
    `Your restored run was refused — ${OTHER_ON_LAND}`,
    {
      timeout: 60_000,
    },
  );
  expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
});

test('two files refused for land, both before the index: the page goes back to before the first', async ({
  page,
}) => {
  const release = await openHeld(page);
  const lat0 = await field(page, 'Latitude (°)').inputValue();
  await loadScenario(page, ON_LAND, 'first.json');
  await expect(page.locator('#notice')).toContainText('Loaded "Second ship on land"');
  await loadScenario(page, twoShips('Also on land', 0.02, 22.21), 'second.json');
  await expect(page.locator('#notice')).toContainText('Loaded "Also on land"');
  expect(await field(page, 'Latitude (°)').inputValue()).toBe('22.21');
  expect(lat0).toBe('22.2'); // neither file's
  expect(await landState(page)).toBe('loading');
  release();
  const banner = page.locator('#error-banner');
  await expect(banner).toContainText('second.json was refused — ships[1] ("Other")', { timeout: 60_000 });
  await expect(banner).toContainText(
    'Found once the coastline was ready: the page is back to before the load.',
  );
  // not back to first.json (refused too), but to what was there before it
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat0);
  await start(page);
  expect((await shipNames(page))?.length).toBe(1);
});

/** A file the CLI refuses for its traffic: an area in inland France, no start on water for any ship. */
const INLAND = {
  ...example,
  name: 'Traffic inland',
  ships: [own],
  traffic: { seed: 1, count: 10, area: { south: 45, west: 2, north: 46, east: 3 } },
};
/** What the CLI says of INLAND's traffic (and the page once the coastline is there). */
const INLAND_REFUSED = 'traffic.area: no start on water and clear of the other ships found for ship 1';

test('the fixture: the CLI refuses traffic whose area is all land', () => {
  const refused = cli(INLAND);
  expect(refused.code).toBe(2);
  expect(refused.stderr).toContain(INLAND_REFUSED);
});

for (const when of ['idle', 'started'] as const)
  test(`traffic the CLI refuses (its area all land), loaded before the index is ready (${when}): refused when it comes, and Start never runs it`, async ({
    page,
  }) => {
    const release = await openHeld(page);
    await loadScenario(page, INLAND, 'inland.json');
    await expect(page.locator('#notice')).toContainText('Loaded "Traffic inland": 1 ship(s)');
    expect(await landState(page)).toBe('loading');
    if (when === 'started') {
      await start(page);
      await expect.poll(async () => (await shipNames(page))?.length).toBe(11);
    }
    release();
    const banner = page.locator('#error-banner');
    await expect(banner).toContainText(`inland.json was refused — ${INLAND_REFUSED}`, { timeout: 60_000 });
    await expect(banner).toContainText(
      when === 'started'
        ? 'Found once the coastline was ready: the run started from it is stopped; the page is back to before the load.'
        : 'Found once the coastline was ready: the page is back to before the load.',
    );
    await expect(banner).not.toContainText('check failed');
    expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
    // Start runs what is there now: the form's own ship, none of the file's traffic
    await start(page);
    await expect.poll(() => shipNames(page)).toEqual(['Own ship']);
  });

test('traffic the CLI refuses, loaded once the index is ready: refused at once and nothing changed', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openApp(page);
  await expect.poll(() => landState(page), { timeout: 60_000 }).toBe('ready');
  const lat0 = await field(page, 'Latitude (°)').inputValue();
  await start(page);
  await page.waitForFunction(() => (window.__mts.snapshot()?.tS ?? 0) >= 1);
  await loadScenario(page, INLAND, 'inland.json');
  await expect(page.locator('#error-banner')).toContainText(`inland.json was not loaded — ${INLAND_REFUSED}`);
  await expect(page.locator('#error-banner')).toContainText('Nothing was changed.');
  // the run goes on, not kept away behind an Undo; the form is as it was
  await expect(page.getByText('Load scenario: your run at t =')).toHaveCount(0);
  expect(await page.evaluate(() => window.__mts.state())).toBe('running');
  expect(await field(page, 'Latitude (°)').inputValue()).toBe(lat0);
  expect((await shipNames(page))?.length).toBe(1);
});

for (const when of ['before Start', 'after Start'] as const)
  test(`a file the CLI accepts, loaded before the index is ready, runs all its ships (index ${when})`, async ({
    page,
  }) => {
    const release = await openHeld(page);
    await loadScenario(page, ON_WATER, 'water.json');
    await expect(page.locator('#notice')).toContainText('Loaded "Both on water": 2 ship(s)');
    expect(await landState(page)).toBe('loading');
    if (when === 'after Start') await start(page);
    release();
    await expect.poll(() => landState(page), { timeout: 60_000 }).toBe('ready');
    if (when === 'before Start') await start(page);
    // long enough for the file's land answer (it follows the index) to have come
    await page.waitForFunction(() => (window.__mts.snapshot()?.tS ?? 0) >= 3);
    expect(await shipNames(page)).toEqual(['Own', 'Other']);
    expect(await page.evaluate(() => window.__mts.state())).toBe('running');
    await expect(page.locator('#error-banner')).toBeEmpty();
  });

test('traffic generated before the index is ready is generated again on water when it comes: the CLI accepts every start', async ({
  page,
}) => {
  const release = await openHeld(page, 120_000);
  // the default area: the Singapore Strait, with Singapore and Batam in it
  await generateTraffic(page);
  expect(await landState(page)).toBe('loading');
  const saved = async () => {
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Save scenario' }).click();
    const path = await (await download).path();
    return JSON.parse(readFileSync(path, 'utf8')) as { ships: { name: string }[] };
  };
  // without the coastline some of these start on land: the CLI refuses the file as it is now
  const before = await saved();
  expect(before.ships).toHaveLength(201);
  const refused = cli(before);
  expect(refused.code).toBe(2);
  expect(refused.stderr).toContain('starts on land');
  release();
  await expect(page.locator('#notice')).toContainText(
    "Generated 200 ships (seed 1) again, now with the coastline: the CLI's ships, none on land.",
    { timeout: 60_000 },
  );
  const after = await saved();
  expect(after.ships).toHaveLength(201);
  expect(cli(after)).toEqual({ code: 0, stderr: '' });
});

test('traffic generated before the index is ready and already running keeps its ships, and the run is told they were not checked for land', async ({
  page,
}) => {
  const release = await openHeld(page, 120_000);
  await generateTraffic(page);
  await start(page);
  await expect.poll(async () => (await shipNames(page))?.length).toBe(201);
  const names = await shipNames(page);
  release();
  await expect(page.locator('#error-banner')).toContainText(
    "The run's traffic was generated before the coastline was ready and was not checked for land: Reset and Generate again",
    { timeout: 60_000 },
  );
  expect(await page.evaluate(() => window.__mts.state())).toBe('running');
  expect(await shipNames(page)).toEqual(names);
});

test('traffic generated before the index is ready in an area all land: removed when it comes (the CLI places none), Start runs the own ship only', async ({
  page,
}) => {
  const release = await openHeld(page);
  await page.locator('summary', { hasText: 'Generate traffic' }).click();
  const gen = page.locator('.generate-form');
  await gen.getByLabel('Seed').fill('1');
  await gen.getByLabel('Ships').fill('10');
  for (const [label, v] of [
    ['South (°)', '45'],
    ['West (°)', '2'],
    ['North (°)', '46'],
    ['East (°)', '3'],
  ])
    await gen.getByLabel(label, { exact: true }).fill(v);
  await gen.getByRole('button', { name: 'Generate traffic' }).click();
  await expect(page.locator('#notice')).toContainText('Generated 10 ships (seed 1). Press Start.');
  release();
  await expect(page.locator('#error-banner')).toContainText(
    `Traffic was not generated again with the coastline — ${INLAND_REFUSED}`,
    { timeout: 60_000 },
  );
  await expect(page.locator('#error-banner')).toContainText('the ships generated without it are removed.');
  await start(page);
  await expect.poll(() => shipNames(page)).toEqual(['Own ship']);
});
