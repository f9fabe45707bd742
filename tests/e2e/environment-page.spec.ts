/**
 * Issue 11 on the page: the Environment panel (current and wind, checked by the file schema's
 * rules), wind and current arrows on the offline map and on the Google adapter (against the
 * STAND-IN of the Google Maps API in tests/e2e/support — not Google), the readouts, the engine
 * telegraph by keyboard (W/S) and by its control, Save → reload/load replaying environment and
 * engine orders exactly (against `npm run simulate` on the saved file), and the stopping trial.
 * Screenshots go to test-results/screens/environment-*.png.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { field, fill, openApp, readout, readoutNumber, snapshot, waitForSimTime } from './page-helpers';
import { cliRowAt } from './support/cli';
import { openWithGoogleStandIn } from './support/google-stand-in-route';

const CURRENT_COLOR = '#00838f';
const WIND_COLOR = '#6a1b9a';

async function chooseMmg(page: Page): Promise<void> {
  await page.getByLabel('Model', { exact: true }).selectOption('mmg');
  await expect(page.getByLabel('MMG preset', { exact: true })).toHaveValue('KVLCC2');
}

async function setEnvironment(
  page: Page,
  v: { setDeg?: string; driftKn?: string; fromDeg?: string; windKn?: string },
): Promise<void> {
  await fill(page, 'Current set (° to)', v.setDeg ?? '');
  await fill(page, 'Current drift (kn)', v.driftKn ?? '');
  await fill(page, 'Wind from (°)', v.fromDeg ?? '');
  await fill(page, 'Wind speed (kn)', v.windKn ?? '');
  await page.getByRole('button', { name: 'Apply environment' }).click();
}

const envStatus = (page: Page) => page.locator('#environment-status');
const envError = (page: Page) => page.locator('#environment-error');
const orders = (page: Page) => page.getByRole('group', { name: 'Engine orders' });
const telegraphStatus = (page: Page) => page.locator('#telegraph-status');

/** Initial bearing from a to b, degrees (local flat approximation: the arrows are < 1 km). */
function bearingDeg(a: { lat: number; lng: number }, b: { lat: number; lng: number }): number {
  const dn = b.lat - a.lat;
  const de = (b.lng - a.lng) * Math.cos((a.lat * Math.PI) / 180);
  return ((((Math.atan2(de, dn) * 180) / Math.PI) % 360) + 360) % 360;
}

/** Keys go to the page, not to a field. */
async function pressKey(page: Page, key: string): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press(key);
}

test.describe('environment and engine telegraph in the page', () => {
  test('current and wind: readouts and both arrows at the ship on the offline map', async ({ page }) => {
    await openApp(page);
    await chooseMmg(page);
    await setEnvironment(page, { setDeg: '90', driftKn: '1.5', fromDeg: '270', windKn: '25' });
    await expect(envStatus(page)).toHaveText('Next Start: current 1.5 kn to 90°; wind 25 kn from 270°.');
    await expect(page.locator('.environment-panel')).toContainText('Wind acts on MMG ships only');
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');
    await waitForSimTime(page, 60);
    await expect(readout(page, 'Current (kn, to °)')).toHaveText('1.50 to 090.0');
    await expect(readout(page, 'Wind (kn, from °)')).toHaveText('25.0 from 270.0');
    // Heading north, current to the east: over ground faster and set to starboard.
    expect(await readoutNumber(page, 'Speed over ground (kn)')).toBeGreaterThan(
      (await readoutNumber(page, 'Speed through water (kn)')) + 0.05,
    );
    expect(await readoutNumber(page, 'Course over ground (°)')).toBeGreaterThan(3);
    const arrows = await page.evaluate(() => window.__mts.map().environmentArrows!());
    const own = (await snapshot(page)).ships[0];
    expect(arrows.current).toHaveLength(5);
    expect(arrows.wind).toHaveLength(5);
    // The current arrow starts at the ship and points to the set; the wind arrow points downwind.
    expect(arrows.current![0].lat).toBeCloseTo(own.latDeg, 2);
    expect(bearingDeg(arrows.current![0], arrows.current![1])).toBeCloseTo(90, 0);
    expect(bearingDeg(arrows.wind![0], arrows.wind![1])).toBeCloseTo(90, 0);
    await page.getByRole('button', { name: 'Pause' }).click();
    await page.screenshot({ path: 'test-results/screens/environment-arrows-offline.png' });
    // Reset removes the arrows with the ship.
    await page.getByRole('button', { name: 'Reset' }).click();
    const gone = await page.evaluate(() => window.__mts.map().environmentArrows!());
    expect(gone).toEqual({ wind: null, current: null });
  });

  test('stand-in Google Maps: the arrows are Polylines through the adapter, redrawn as the ship moves', async ({
    page,
  }) => {
    await openWithGoogleStandIn(page, 'stand-in-test-key');
    await chooseMmg(page);
    await setEnvironment(page, { setDeg: '180', driftKn: '2', fromDeg: '45', windKn: '30' });
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');
    await waitForSimTime(page, 30);
    const lines = (color: string) =>
      page.evaluate((c) => {
        type Line = {
          strokeColor?: string;
          getMap(): unknown;
          getPath(): { getArray(): { lat(): number; lng(): number }[] };
        };
        const all = (window.__googleStandIn!.polylines as unknown as Line[]).filter(
          (l) => l.strokeColor === c && l.getMap(),
        );
        return all.map((l) =>
          l
            .getPath()
            .getArray()
            .map((p) => ({ lat: p.lat(), lng: p.lng() })),
        );
      }, color);
    const current = await lines(CURRENT_COLOR);
    const wind = await lines(WIND_COLOR);
    expect(current).toHaveLength(1);
    expect(wind).toHaveLength(1);
    expect(bearingDeg(current[0][0], current[0][1])).toBeCloseTo(180, 0);
    expect(bearingDeg(wind[0][0], wind[0][1])).toBeCloseTo(225, 0);
    const before = current[0][0];
    await waitForSimTime(page, 60);
    const later = (await lines(CURRENT_COLOR))[0][0];
    expect(later.lat).not.toBe(before.lat); // it follows the ship
    await page.getByRole('button', { name: 'Pause' }).click();
    await page.screenshot({ path: 'test-results/screens/environment-arrows-google-stand-in.png' });
  });

  test('telegraph: S and W on the keyboard, the control, the help lists the keys; speed follows', async ({
    page,
  }) => {
    await openApp(page);
    // Nomoto (the form's default): no astern.
    await expect(orders(page).getByRole('button', { name: 'Full Astern', exact: true })).toBeDisabled();
    await page.getByRole('button', { name: 'Start' }).click();
    // ×50: the speeds are read after 2 min of each order, give or take a few seconds.
    await page.getByLabel('Time acceleration').selectOption('50');
    await waitForSimTime(page, 5);
    await expect(telegraphStatus(page)).toHaveText('Ordered: Full Ahead');
    await pressKey(page, 's');
    await expect(telegraphStatus(page)).toHaveText('Ordered: Half Ahead');
    await expect(orders(page).getByRole('button', { name: 'Half Ahead', exact: true })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    const t0 = (await snapshot(page)).tS;
    await waitForSimTime(page, t0 + 120);
    const sogHalf = await readoutNumber(page, 'Speed over ground (kn)');
    expect(sogHalf).toBeLessThan(15.0);
    expect(sogHalf).toBeGreaterThan(0.75 * 15.5);
    await orders(page).getByRole('button', { name: 'Stop', exact: true }).click();
    await expect(telegraphStatus(page)).toHaveText('Ordered: Stop');
    const t1 = (await snapshot(page)).tS;
    await waitForSimTime(page, t1 + 120);
    expect(await readoutNumber(page, 'Speed over ground (kn)')).toBeLessThan(sogHalf - 1);
    await pressKey(page, 'w');
    await expect(telegraphStatus(page)).toHaveText('Ordered: Dead Slow Ahead');
    // S at Stop would be astern: a Nomoto ship stays at Stop.
    await pressKey(page, 's');
    await pressKey(page, 's');
    await expect(telegraphStatus(page)).toHaveText('Ordered: Stop');
    const history = await page.evaluate(() => window.__mts.snapshot()!.ships[0].engineOrder);
    expect(history).toBe('stop');
    await pressKey(page, 'Shift+Slash');
    const help = page.getByRole('dialog', { name: 'Keyboard controls' });
    await expect(help).toContainText('Engine telegraph one notch ahead');
    await expect(help.getByRole('row').filter({ hasText: 'one notch astern' })).toContainText('S');
    await page.keyboard.press('Escape');
    await page.screenshot({ path: 'test-results/screens/environment-telegraph.png' });
  });

  test('saved with environment and engine orders: reload restores it bit for bit, the file replays as the CLI', async ({
    page,
  }, testInfo) => {
    test.setTimeout(180_000);
    await openApp(page);
    await chooseMmg(page);
    await setEnvironment(page, { setDeg: '45', driftKn: '1', fromDeg: '300', windKn: '20' });
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');
    await waitForSimTime(page, 20);
    await pressKey(page, 's'); // Half Ahead
    await fill(page, 'Rudder command (°)', 10);
    await waitForSimTime(page, 60);
    await orders(page).getByRole('button', { name: 'Slow Astern', exact: true }).click();
    await waitForSimTime(page, 100);
    await page.getByRole('button', { name: 'Pause' }).click();
    await expect.poll(() => page.evaluate(() => window.__mts.state())).toBe('paused');
    const driven = await snapshot(page);
    expect(driven.ships[0].engineOrder).toBe('slow_astern');
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Save scenario' }).click();
    const file = testInfo.outputPath('environment-run.json');
    await (await download).saveAs(file);
    const saved = JSON.parse(readFileSync(file, 'utf8'));
    expect(saved.environment).toEqual({
      current: { setDeg: 45, driftKn: 1 },
      wind: { fromDeg: 300, speedKn: 20, gustKn: 0, seed: 1 },
    });
    expect(saved.ships[0].engineCommands.map((c: { order: string }) => c.order)).toEqual([
      'half_ahead',
      'slow_astern',
    ]);

    // A reload replays the recorded run to the same step: the same bits.
    await page.reload();
    await expect.poll(() => page.evaluate(() => window.__mts.state())).toBe('paused');
    const restored = await snapshot(page);
    expect(restored.stepCount).toBe(driven.stepCount);
    for (const k of ['latDeg', 'lngDeg', 'headingDeg', 'speedKn', 'sogKn', 'cogDeg', 'driftDeg'] as const)
      expect(restored.ships[0][k]).toBe(driven.ships[0][k]);
    expect(restored.ships[0].engineOrder).toBe('slow_astern');
    // The telegraph and the Environment panel show the restored run's.
    await expect(telegraphStatus(page)).toContainText('Ordered: Slow Astern');
    await expect(field(page, 'Current drift (kn)')).toHaveValue('1');
    await expect(field(page, 'Wind from (°)')).toHaveValue('300');

    // The CLI on the saved file gives the driven run's values at the same time.
    const row = cliRowAt(file, driven.tS);
    expect(Number(row[6])).toBeCloseTo(driven.ships[0].headingDeg, 5);
    expect(Number(row[2])).toBeCloseTo(driven.ships[0].latDeg, 7);

    // Loaded on the page: the panel shows the file's environment, Start replays it.
    await page.getByRole('button', { name: 'Reset' }).click();
    await page.locator('input[type=file]').setInputFiles(file);
    await expect(page.getByText(/Loaded/)).toBeVisible();
    await expect(field(page, 'Current drift (kn)')).toHaveValue('1');
    await expect(field(page, 'Wind from (°)')).toHaveValue('300');
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('50');
    await waitForSimTime(page, 95);
    await page.getByRole('button', { name: 'Pause' }).click();
    const replay = await snapshot(page);
    const r2 = cliRowAt(file, replay.tS);
    expect(Number(r2[6])).toBeCloseTo(replay.ships[0].headingDeg, 5);
    expect(replay.ships[0].engineOrder).toBe('slow_astern');
  });

  test('an environment applied with no run going is kept across a reload, and the next Start uses it', async ({
    page,
  }) => {
    await openApp(page);
    await setEnvironment(page, { setDeg: '90', driftKn: '2', fromDeg: '300', windKn: '20' });
    await expect(envError(page)).toBeEmpty();
    await page.reload();
    await expect(page.locator('.leaflet-container')).toBeVisible();
    await expect(field(page, 'Current set (° to)')).toHaveValue('90');
    await expect(field(page, 'Current drift (kn)')).toHaveValue('2');
    await expect(field(page, 'Wind from (°)')).toHaveValue('300');
    await expect(field(page, 'Wind speed (kn)')).toHaveValue('20');
    // The run has it: a 2 kn current setting east (the default VLCC heads north at 15.5 kn).
    await page.getByRole('button', { name: 'Start' }).click();
    const s = await waitForSimTime(page, 2);
    expect(s.ships[0].sogKn).toBeCloseTo(Math.hypot(15.5, 2), 0);
    expect(s.ships[0].cogDeg).toBeGreaterThan(5);
  });

  test('bad input is refused naming the field, and nothing changes', async ({ page }, testInfo) => {
    await openApp(page);
    await setEnvironment(page, { setDeg: '90', driftKn: '1.5' });
    await expect(envStatus(page)).toHaveText('Next Start: current 1.5 kn to 90°.');
    await setEnvironment(page, { setDeg: '90', driftKn: '11' });
    await expect(envError(page)).toContainText('Current drift (kn): must be ≤ 10 kn');
    await expect(field(page, 'Current drift (kn)')).toHaveAttribute('aria-invalid', 'true');
    await expect(envStatus(page)).toHaveText('Next Start: current 1.5 kn to 90°.');
    await setEnvironment(page, { setDeg: '90', driftKn: '1.5', fromDeg: '0', windKn: '120' });
    await expect(envError(page)).toContainText('Wind speed (kn): must be ≤ 100 kn');
    await expect(field(page, 'Wind speed (kn)')).toHaveAttribute('aria-invalid', 'true');
    await expect(envStatus(page)).toHaveText('Next Start: current 1.5 kn to 90°.');
    await setEnvironment(page, { setDeg: 'east', driftKn: '1.5' });
    await expect(envError(page)).toContainText('Current set (° to): "east" is not a number.');
    await expect(field(page, 'Current set (° to)')).toHaveAttribute('aria-invalid', 'true');
    // "1,000" is a thousands separator, not 1 kn (read as the ship form reads numbers).
    await setEnvironment(page, { setDeg: '90', driftKn: '1,000' });
    await expect(envError(page)).toContainText(
      'Current drift (kn): "1,000" looks like a number with a thousands separator',
    );
    await expect(envStatus(page)).toHaveText('Next Start: current 1.5 kn to 90°.');
    // An unknown engine order in a file: refused by name, the form and environment unchanged.
    const bad = testInfo.outputPath('bad-order.json');
    writeFileSync(
      bad,
      JSON.stringify({
        version: 1,
        ships: [
          {
            name: 'X',
            model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
            lengthM: 100,
            breadthM: 16,
            speedKn: 12,
            rudder: { rateDegPerS: 2 },
            start: { latDeg: 10, lngDeg: 10, headingDeg: 0 },
            engineCommands: [{ atS: 0, order: 'flank_speed' }],
          },
        ],
      }),
    );
    await page.locator('input[type=file]').setInputFiles(bad);
    await expect(
      page.getByRole('alert').filter({ hasText: 'ships[0].engineCommands[0].order: must be one of' }),
    ).toBeVisible();
    await expect(field(page, 'Ship length (m)')).not.toHaveValue('100');
    await expect(envStatus(page)).toHaveText('Next Start: current 1.5 kn to 90°.');
  });

  test('stopping trial (MMG) on the page: Full Astern, track reach with the IMO check', async ({ page }) => {
    test.setTimeout(120_000);
    await openApp(page);
    await chooseMmg(page);
    const panel = page.getByRole('group', { name: 'Trials' });
    await panel.getByLabel('Trial', { exact: true }).selectOption('stopping');
    await page.getByLabel('Time acceleration').selectOption('100');
    await panel.getByRole('button', { name: 'Run trial' }).click();
    await expect(panel.getByRole('status')).toContainText('Running: stopping trial');
    await expect(telegraphStatus(page)).toContainText('Ordered: Full Astern');
    const table = page.getByRole('table', { name: 'Trial results' });
    await expect(table).toBeVisible({ timeout: 90_000 });
    await expect(table.getByRole('row').filter({ hasText: 'Track reach' })).toContainText('Pass');
    const m = await page.evaluate(() => window.__mts.trialResult()!.metrics);
    expect(m.trial).toBe('stopping');
    // The page's trial is the CLI's (same plan, same steps): examples/kvlcc2-stopping-trial.json.
    const cli = JSON.parse(
      execFileSync('npx', ['tsx', 'src/cli/trial.ts', 'examples/kvlcc2-stopping-trial.json', '--stopping'], {
        encoding: 'utf8',
      }),
    );
    expect((m as { trackReachM: number }).trackReachM).toBeCloseTo(cli.trackReachM, 6);
    await page.screenshot({ path: 'test-results/screens/environment-stopping-trial.png' });
  });
});
