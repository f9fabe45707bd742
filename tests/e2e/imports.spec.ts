/**
 * Imports (issue 12.7): an AIS CSV (tests/fixtures/ais-galveston.csv, MarineCadastre columns, three
 * vessels and four bad rows) becomes traffic replaying its reports beside the own ship — in the
 * snapshot, the Traffic table with CPA/TCPA, and on the map — with the bad rows counted in the
 * message; a GPX route (tests/fixtures/route-galveston.gpx) becomes the autopilot's route.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { fill, openApp, snapshot, waitForSimTime } from './page-helpers';
import { sphericalGeodesy } from '../../src/geo/spherical';

const AIS = 'tests/fixtures/ais-galveston.csv';
const GPX = 'tests/fixtures/route-galveston.gpx';

/** The fixture's reports of one MMSI as [t s, lat, lng], read here independently of the app. */
function reports(mmsi: string): [number, number, number][] {
  return readFileSync(AIS, 'utf8')
    .split(/\r?\n/)
    .filter((l) => l.startsWith(`${mmsi},`))
    .map((l) => l.split(','))
    .filter((f) => f.length > 4 && Math.abs(Number(f[2])) <= 90)
    .map((f) => {
      const [, hh, mm, ss] = /T(\d\d):(\d\d):(\d\d)/.exec(f[1])!.map(Number);
      return [(hh - 12) * 3600 + mm * 60 + ss, Number(f[2]), Number(f[3])] as [number, number, number];
    })
    .sort((a, b) => a[0] - b[0])
    .filter((r, i, all) => i === 0 || r[0] !== all[i - 1][0]);
}

/** Linear in time between the reports around tS (legs of a few hundred metres: rhumb ≈ linear). */
function interpolated(rs: [number, number, number][], tS: number) {
  const k = rs.findIndex((r) => r[0] > tS);
  if (k <= 0) throw new Error(`t = ${tS} s is outside the reports (${rs[0][0]}…${rs.at(-1)![0]} s)`);
  const [t0, la0, lo0] = rs[k - 1];
  const [t1, la1, lo1] = rs[k];
  const f = (tS - t0) / (t1 - t0);
  return { lat: la0 + f * (la1 - la0), lng: lo0 + f * (lo1 - lo0) };
}

/** Picks `file` (a path or a buffer) through the button's file chooser. */
async function importFile(
  page: Page,
  button: string,
  file: string | { name: string; mimeType: string; buffer: Buffer },
) {
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: button }).click();
  await (await chooser).setFiles(file);
}

const grid = (page: Page) => page.getByRole('region', { name: 'Traffic' }).getByRole('grid');

test('an AIS CSV replays as traffic beside the own ship: positions as recorded, in the table with CPA, bad rows counted', async ({
  page,
}) => {
  await openApp(page);
  await fill(page, 'Latitude (°)', 29.2);
  await fill(page, 'Longitude (°)', -94.6);
  await fill(page, 'Heading (°)', 0);
  await fill(page, 'Rudder command (°)', 0);
  await importFile(page, 'Import AIS CSV', AIS);
  await expect(page.getByRole('alert')).toContainText(
    'ais-galveston.csv: 3 vessel(s) replay their AIS tracks from 2023-06-01T12:00:00Z (t = 0) for 12.0 min; 4 of 36 rows were not used: 1 LAT not available or out of range, 1 bad MMSI, 1 wrong number of fields, 1 second report at the same time',
  );
  await expect(page.getByRole('alert')).toContainText(
    '1 vessel(s) without a usable Length drawn as 50 × 10 m',
  );
  await expect(grid(page)).toHaveAttribute('aria-rowcount', '5');

  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByLabel('Time acceleration').selectOption('50');
  // t ≈ 200 s (the pause lands a little later under load; still before the pilot boat's last report).
  await waitForSimTime(page, 200);
  await page.getByRole('button', { name: 'Pause' }).click();
  const s = await snapshot(page);
  expect(s.ships.map((x) => [x.name, x.role, x.modelType])).toEqual([
    ['Own ship', 'own', 'nomoto'],
    // In MMSI order.
    ['GULF TRADER, II', 'traffic', 'recorded'],
    ['PILOT BOAT 7', 'traffic', 'recorded'],
    ['ANCHORED ONE', 'traffic', 'recorded'],
  ]);
  for (const [mmsi, name] of [
    ['367111110', 'GULF TRADER, II'],
    ['367222220', 'PILOT BOAT 7'],
  ]) {
    const ship = s.ships.find((x) => x.name === name)!;
    const want = interpolated(reports(mmsi), s.tS);
    const errM = sphericalGeodesy.computeDistanceBetween({ lat: ship.latDeg, lng: ship.lngDeg }, want);
    console.log(`${name} at t = ${s.tS.toFixed(2)} s: ${errM.toFixed(3)} m from the recorded track`);
    expect(errM).toBeLessThan(2);
  }
  const trader = s.ships.find((x) => x.name === 'GULF TRADER, II')!;
  expect(trader.speedKn).toBeCloseTo(10, 1);
  expect(trader.lengthM).toBe(180);
  // The Traffic table lists the recorded ships with SOG and a CPA like any other ship.
  const traderRow = grid(page).getByRole('row').filter({ hasText: 'GULF TRADER, II' });
  await expect(traderRow.getByRole('gridcell').nth(1)).toHaveText('traffic');
  await expect(traderRow.getByRole('gridcell').nth(2)).toHaveText('10.0');
  await expect(traderRow.getByRole('gridcell').nth(4)).toHaveText(/^\d+\.\d\d$/);
  await page.screenshot({ path: 'test-results/imports-ais.png' });

  // Past its last report (t = 480 s) the pilot boat stops where it was last seen.
  await page.getByRole('button', { name: 'Resume' }).click();
  await waitForSimTime(page, 500);
  await page.getByRole('button', { name: 'Pause' }).click();
  const later = await snapshot(page);
  const pilot = later.ships.find((x) => x.name === 'PILOT BOAT 7')!;
  const [, lastLat, lastLng] = reports('367222220').at(-1)!;
  expect(pilot.speedKn).toBe(0);
  expect(
    sphericalGeodesy.computeDistanceBetween(
      { lat: pilot.latDeg, lng: pilot.lngDeg },
      { lat: lastLat, lng: lastLng },
    ),
  ).toBeLessThan(0.05);
});

test('a bad AIS CSV is refused naming what is missing; nothing changes', async ({ page }) => {
  await openApp(page);
  await importFile(page, 'Import AIS CSV', {
    name: 'not-ais.csv',
    mimeType: 'text/csv',
    buffer: Buffer.from('MMSI,LAT,LON\n367000000,29,-94\n'),
  });
  await expect(page.getByRole('alert')).toContainText(
    'not-ais.csv was not imported — (header): has no BaseDateTime column',
  );
  await expect(page.getByRole('alert')).toContainText('Nothing was changed.');
  await expect(page.getByRole('region', { name: 'Traffic' })).toBeHidden();
});

test('a GPX route becomes the autopilot route and the ship follows it', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await fill(page, 'Latitude (°)', 29.2);
  await fill(page, 'Longitude (°)', -94.6);
  await fill(page, 'Heading (°)', 0);
  await fill(page, 'Ship length (m)', 120);
  await fill(page, 'Ship breadth (m)', 20);
  await fill(page, 'Ship speed (kn)', 18);
  await fill(page, 'Rudder command (°)', 0);
  await page.getByRole('button', { name: 'Start' }).click();
  await importFile(page, 'Import GPX route', GPX);
  await expect(
    page.getByText(
      'route-galveston.gpx: 3 waypoints from its route "Galveston approach". Press Follow route.',
    ),
  ).toBeVisible();
  await expect(page.locator('#autopilot-route')).toContainText('Route: 3 waypoints');
  await expect(page.locator('#map').getByText('WP3', { exact: true })).toHaveCount(1);
  // The map shows the imported route: every waypoint label inside the map (once the view has moved).
  const mapBox = (await page.locator('#map').boundingBox())!;
  const inside = async (wp: string) => {
    const b = await page.locator('#map').getByText(wp, { exact: true }).boundingBox();
    return (
      !!b &&
      b.x > mapBox.x &&
      b.x + b.width < mapBox.x + mapBox.width &&
      b.y > mapBox.y &&
      b.y + b.height < mapBox.y + mapBox.height
    );
  };
  for (const wp of ['WP1', 'WP2', 'WP3']) await expect.poll(() => inside(wp)).toBe(true);
  await page.getByRole('button', { name: 'Follow route' }).click();
  await expect(page.locator('#autopilot-status')).toContainText('Route: to waypoint 1 of 3');
  await page.getByLabel('Time acceleration').selectOption('100');
  await expect(page.locator('#autopilot-status')).toContainText('Route: to waypoint 3 of 3', {
    timeout: 90_000,
  });
  const s = await snapshot(page);
  // On the last leg (WP2 → WP3 runs north-east): heading roughly that way, near the leg.
  expect(s.ships[0].headingDeg).toBeGreaterThan(0);
  expect(s.ships[0].headingDeg).toBeLessThan(90);
  await page.screenshot({ path: 'test-results/imports-gpx.png' });
});

test("a GPX file that is not well-formed XML: the browser's error in one clause, not run into its page headings", async ({
  page,
}) => {
  await openApp(page);
  await importFile(page, 'Import GPX route', {
    name: 'broken.gpx',
    mimeType: 'application/gpx+xml',
    buffer: Buffer.from('<gpx><rte><rtept lat="29" lon="-94"></rte></gpx>'),
  });
  const alert = page.getByRole('alert');
  await expect(alert).toContainText(
    /^broken\.gpx was not imported — \(file\): is not well-formed XML \(.+\)\. The route was not changed\.$/,
  );
  await expect(alert).not.toContainText('Below is a rendering');
  await expect(alert).not.toContainText('This page contains');
});
