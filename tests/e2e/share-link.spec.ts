/**
 * Share links (issue 12.5): "Copy link" on a driven run puts exactly what Save scenario writes into
 * the URL fragment; opening the link in a fresh browser loads it through the file loader and the
 * recorded command replays. Truncated, edited or invalid links get a clear message and the default
 * page; a scenario too big for a link is refused with its size.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Browser, type Page } from '@playwright/test';
import { fill, openApp, waitForSimTime } from './page-helpers';
import { decodeShare, encodeShare, shareValueOf } from '../../src/io/shareLink';

const CROSSING = readFileSync('examples/encounter-crossing.json', 'utf8');

async function freshPage(browser: Browser, url: string): Promise<Page> {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto(url);
  await expect(page.locator('.leaflet-container')).toBeVisible();
  return page;
}

const state = (page: Page) => page.evaluate(() => window.__mts.state());

test('Copy link on a driven run: the link holds what Save scenario writes, and opens elsewhere with the command replaying', async ({
  page,
  context,
  browser,
}, testInfo) => {
  test.setTimeout(120_000); // a run, then the link opened in a second browser context
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page);
  // A setting in this page's address (?nmea=) is not passed on in the link.
  await page.goto('/?nmea=ws://127.0.0.1:9');
  await expect(page.locator('.leaflet-container')).toBeVisible();
  await page.locator('input[type=file]').setInputFiles({
    name: 'crossing.json',
    mimeType: 'application/json',
    buffer: Buffer.from(CROSSING),
  });
  await expect(page.getByText(/Loaded "Crossing/)).toBeVisible();
  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByLabel('Time acceleration').selectOption('10');
  await waitForSimTime(page, 5);
  await fill(page, 'Rudder command (°)', 10);
  await waitForSimTime(page, 15);
  await page.getByRole('button', { name: 'Pause' }).click();

  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByText(/Link copied \([\d,]+ characters\)/)).toBeVisible();
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(await page.getByRole('textbox', { name: 'Share link' }).inputValue()).toBe(link);
  expect(link).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/#scenario=[A-Za-z0-9_-]+$/);
  console.log(`share link of the driven crossing: ${link.length} characters`);

  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save scenario' }).click();
  const saved = testInfo.outputPath('saved.json');
  await (await download).saveAs(saved);
  const fromLink = JSON.parse(await decodeShare(shareValueOf(new URL(link).hash)!));
  expect(fromLink).toEqual(JSON.parse(readFileSync(saved, 'utf8')));
  const cmd = fromLink.ships[0].rudderCommands.find((c: { deg: number }) => c.deg === 10);
  expect(cmd.atS).toBeGreaterThanOrEqual(5);

  // Another browser (no shared storage) opens the link.
  const other = await freshPage(browser, link);
  await expect(
    other.getByText(/Loaded "Interactive run": 2 ship\(s\), ship 1's 1 later rudder command\(s\) replay/),
  ).toBeVisible();
  expect(new URL(other.url()).hash).toBe(''); // a reload restores the session, not the link
  expect(await state(other)).toBe('idle');
  await expect(other.getByRole('textbox', { name: 'Latitude (°)', exact: true })).toHaveValue('6');
  await other.screenshot({ path: 'test-results/share-link-opened.png' });
  await other.getByRole('button', { name: 'Start' }).click();
  await other.getByLabel('Time acceleration').selectOption('10');
  const s = await waitForSimTime(other, cmd.atS + 1);
  expect(s.ships.map((x) => x.name)).toEqual(['Own', 'Crosser']);
  expect(s.ships[0].rudderCommandDeg).toBe(10);
  await other.context().close();
});

test('a truncated or edited link: a clear message and the default page, nothing loaded', async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000); // four page loads, each its own browser context
  await openApp(page);
  const defaultLat = await page.getByRole('textbox', { name: 'Latitude (°)', exact: true }).inputValue();
  const value = await encodeShare(JSON.stringify(JSON.parse(CROSSING)));
  const origin = new URL(page.url()).origin;

  const cut = await freshPage(browser, `${origin}/#scenario=${value.slice(0, Math.floor(value.length / 2))}`);
  await expect(cut.getByRole('alert')).toContainText(
    'This share link could not be opened: it is damaged or cut short (it does not unpack). The default page is shown; nothing was loaded.',
  );
  expect(new URL(cut.url()).hash).toBe('');
  expect(await state(cut)).toBe('idle');
  await expect(cut.getByRole('textbox', { name: 'Latitude (°)', exact: true })).toHaveValue(defaultLat);
  await cut.screenshot({ path: 'test-results/share-link-truncated.png' });
  // The default page works: Start runs the form's ship.
  await cut.getByRole('button', { name: 'Start' }).click();
  await waitForSimTime(cut, 0.5);
  await cut.context().close();

  const edited = await freshPage(
    browser,
    `${origin}/#scenario=${value.slice(0, 30)}%3Cb%3E${value.slice(30)}`,
  );
  await expect(edited.getByRole('alert')).toContainText('characters a share link never contains');
  await edited.context().close();

  // Unpacks fine but is no valid scenario: the loader's own message, naming the field.
  const bad = JSON.parse(CROSSING);
  bad.ships[0].speedKn = 0;
  const invalid = await freshPage(browser, `${origin}/#scenario=${await encodeShare(JSON.stringify(bad))}`);
  await expect(invalid.getByRole('alert')).toContainText('The share link was not loaded — ships[0].speedKn');
  await expect(invalid.getByRole('alert')).toContainText('Nothing was changed.');
  await expect(invalid.getByRole('textbox', { name: 'Latitude (°)', exact: true })).toHaveValue(defaultLat);
  await invalid.context().close();
});

test('a scenario too big for a link is refused with its size and the advice to save the file', async ({
  page,
}) => {
  await openApp(page);
  // 1 500 ships with distinct values (deterministic): far more than a link can carry.
  const base = JSON.parse(CROSSING);
  let x = 12345;
  const rnd = () => (x = (x * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
  const ships = Array.from({ length: 1500 }, (_, i) => ({
    ...base.ships[1],
    name: `T${i}`,
    start: { latDeg: 6 + rnd(), lngDeg: 109 + rnd(), headingDeg: Math.floor(rnd() * 3600) / 10 },
  }));
  await page.locator('input[type=file]').setInputFiles({
    name: 'big.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...base, ships: [base.ships[0], ...ships] })),
  });
  await expect(page.getByText(/Loaded "Crossing/)).toBeVisible();
  await page.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.getByRole('alert')).toContainText(
    /This scenario is too big for a link \([\d,]+ characters; links are kept under 32,000 so every browser opens them\)\. Use Save scenario and send the file\./,
  );
  await expect(page.getByRole('textbox', { name: 'Share link' })).toBeHidden();
  // Nothing started or changed.
  expect(await state(page)).toBe('idle');
  expect(await page.evaluate(() => window.__mts.snapshot())).toBeNull();
});

test('a link pasted into a tab already on the page is opened as a link opened anew; a bad one says what is on screen', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openApp(page);
  const value = await encodeShare(CROSSING);
  // idle: the link's scenario is loaded, and the fragment taken off the address
  await page.evaluate((v) => (location.hash = `#scenario=${v}`), value);
  await expect(page.getByText(/Loaded "Crossing/)).toBeVisible();
  expect(new URL(page.url()).hash).toBe('');
  // a run going, then a damaged link: the run goes on, and the message says so
  await page.getByRole('button', { name: 'Start' }).click();
  await waitForSimTime(page, 1);
  await page.evaluate(
    (v) => (location.hash = `#scenario=${v}`),
    value.slice(0, Math.floor(value.length / 2)),
  );
  const alert = page.getByRole('alert');
  await expect(alert).toContainText(
    /This share link could not be opened: it is damaged or cut short \(it does not unpack\)\. Your run at t = \d+\.\d s is shown, as it was; nothing was loaded\./,
  );
  await expect(alert).not.toContainText('The default page is shown');
  expect(await state(page)).toBe('running');
});

test('a bad link opened over a restored run: the message names the restored run, not the default page', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openApp(page);
  await page.getByRole('button', { name: 'Start' }).click();
  await waitForSimTime(page, 2);
  const steps = await page.evaluate(() => window.__mts.snapshot()!.stepCount);
  await expect
    .poll(() => page.evaluate(() => window.__mts.sessionSave().writtenStepCount ?? 0), { timeout: 30_000 })
    .toBeGreaterThanOrEqual(steps);
  const value = await encodeShare(CROSSING);
  // the same tab, a new page load (the query differs) with a cut link
  await page.goto(`/?again=1#scenario=${value.slice(0, 40)}`);
  await expect(page.locator('#notice')).toContainText('Restored your run at t =', { timeout: 30_000 });
  const alert = page.getByRole('alert');
  await expect(alert).toContainText(/Your run at t = \d+\.\d s is shown, as it was; nothing was loaded\./);
  await expect(alert).not.toContainText('The default page is shown');
  expect(await state(page)).toBe('paused');
});
