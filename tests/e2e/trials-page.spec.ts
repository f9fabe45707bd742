/**
 * Issue 5 in the page: the MMG model picker, trials with the automatic helmsman in the live view
 * (results table with IMO pass/fail, map markers), model ghosts under the same commands, and the
 * K′/T′ fit of a recorded run. Screenshots go to test-results/screens/trial-*.png.
 */
import { expect, test, type Page } from '@playwright/test';
import {
  field,
  fill,
  mapAnimationDone,
  openApp,
  readoutNumber,
  snapshot,
  waitForSimTime,
} from './page-helpers';

const trials = (page: Page) => page.getByRole('group', { name: 'Trials' });
const resultsTable = (page: Page) => page.getByRole('table', { name: 'Trial results' });
/** The value cell and the IMO cell of a row of a result table. */
async function rowCells(page: Page, table: string, quantity: string): Promise<string[]> {
  const row = page
    .getByRole('table', { name: table })
    .getByRole('row')
    .filter({
      has: page.getByRole('rowheader', { name: quantity, exact: true }),
    });
  return row.getByRole('cell').allTextContents();
}

/** The right-hand panel scrolls inside a 720-px window: screenshot a part of it in a tall window. */
async function shootTall(page: Page, selector: string, path: string): Promise<void> {
  await page.setViewportSize({ width: 1280, height: 2000 });
  await page.locator(selector).screenshot({ path });
  await page.setViewportSize({ width: 1280, height: 720 });
}

async function chooseMmg(page: Page): Promise<void> {
  await page.getByLabel('Model', { exact: true }).selectOption('mmg');
  await expect(page.getByLabel('MMG preset', { exact: true })).toHaveValue('KVLCC2');
}

test.describe('trials, MMG and ghosts in the page', () => {
  test('MMG KVLCC2: L/B fixed by the preset, speed drops in a turn, drift is non-zero', async ({ page }) => {
    await openApp(page);
    await fill(page, 'Ship length (m)', 200);
    await chooseMmg(page);
    await expect(field(page, 'Ship length (m)')).toHaveValue('320');
    await expect(field(page, 'Ship breadth (m)')).toHaveValue('58');
    await expect(field(page, 'Ship length (m)')).toHaveJSProperty('readOnly', true);
    await expect(field(page, 'K′')).toBeDisabled();
    await expect(field(page, 'T′')).toBeDisabled();
    await expect(page.locator('#model-note')).toContainText('approach speed');
    await fill(page, 'Rudder command (°)', 35);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('100');
    const s = await waitForSimTime(page, 300);
    const own = s.ships[0];
    expect(own.modelType).toBe('mmg');
    expect(own.speedKn).toBeLessThan(12);
    expect(own.driftDeg).toBeGreaterThan(5);
    expect(await readoutNumber(page, 'Speed through water (kn)')).toBeLessThan(12);
    expect(await readoutNumber(page, 'Drift angle (°)')).toBeGreaterThan(5);
    const cog = await readoutNumber(page, 'Course over ground (°)');
    const hdg = await readoutNumber(page, 'Heading (°)');
    expect(Math.abs(((hdg - cog + 540) % 360) - 180)).toBeGreaterThan(5); // COG = ψ − β
    await page.screenshot({ path: 'test-results/screens/trial-mmg-running.png' });
  });

  test('turning circle 35° starboard (MMG KVLCC2) at ×100: results table with IMO pass, map markers', async ({
    page,
  }) => {
    test.setTimeout(150_000);
    await openApp(page);
    await chooseMmg(page);
    const panel = trials(page);
    await panel.getByLabel('Trial', { exact: true }).selectOption('turning');
    // "1,000" is refused with a message naming the field, not read as a 1° trial.
    await panel.getByLabel('Trial rudder angle (°)').fill('1,000');
    await panel.getByRole('button', { name: 'Run trial' }).click();
    await expect(
      panel.getByText(/^Trial rudder angle \(°\): "1,000" looks like a number with a thousands separator/),
    ).toBeVisible();
    expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
    await panel.getByLabel('Trial rudder angle (°)').fill('35');
    await panel.getByLabel('Rudder to').selectOption('1');
    await page.getByLabel('Time acceleration').selectOption('100');
    await panel.getByRole('button', { name: 'Run trial' }).click();
    await expect(panel.getByRole('status')).toContainText('Running: turning circle, 35° starboard');
    // The helmsman has the helm: a manual command is refused.
    await page.waitForFunction(() => (window.__mts.snapshot()?.tS ?? 0) > 20);
    await page.getByRole('button', { name: 'Run trial' }).focus();
    await page.keyboard.press('Digit0');
    expect((await snapshot(page)).ships[0].rudderCommandDeg).toBe(35);

    await expect(resultsTable(page)).toBeVisible({ timeout: 120_000 });
    await expect(page.getByRole('button', { name: 'Resume' })).toBeVisible();
    const adv = await rowCells(page, 'Trial results', 'Advance (at 90°)');
    expect(adv[0]).toMatch(/^\d+ m \(\d\.\d\d L\)$/);
    expect(adv[1]).toBe('≤ 1440 m (4.5 L)');
    expect(adv[2]).toBe('Pass');
    const td = await rowCells(page, 'Trial results', 'Tactical diameter (at 180°)');
    expect(td[1]).toBe('≤ 1600 m (5 L)');
    expect(td[2]).toBe('Pass');
    // Same code as `npm run -s trial -- examples/kvlcc2-mmg-turn.json --turning 35` (advance 1002 m, TD 996 m).
    const r = await page.evaluate(() => window.__mts.trialResult()?.metrics);
    expect(r?.trial).toBe('turning');
    if (r?.trial !== 'turning') throw new Error('no turning result');
    expect(r.advanceM!).toBeCloseTo(1002.2497, 3);
    expect(r.tacticalDiameterM!).toBeCloseTo(996.1153, 3);
    expect(adv[0]).toBe(`${r.advanceM!.toFixed(0)} m (${(r.advanceM! / 320).toFixed(2)} L)`);
    expect(r.speedLossPct!).toBeGreaterThan(30);
    await expect(page.getByText('IMO MSC.137(76): all 2 criteria pass.')).toBeVisible();

    const labels = page.locator('#map .leaflet-tooltip');
    await expect(labels.filter({ hasText: /^Advance \d+ m$/ })).toHaveCount(1);
    await expect(labels.filter({ hasText: /^Transfer \d+ m$/ })).toHaveCount(1);
    await expect(labels.filter({ hasText: /^Tactical diameter \d+ m$/ })).toHaveCount(1);
    await expect(labels.filter({ hasText: 'Rudder execute' })).toHaveCount(1);
    // The map zooms to the trial when it ends: let the zoom animation settle before the screenshots.
    await mapAnimationDone(page);
    await page.screenshot({ path: 'test-results/screens/trial-turning-page.png' });
    await page.locator('#map').screenshot({ path: 'test-results/screens/trial-turning-map.png' });
    await shootTall(page, '#trials-details', 'test-results/screens/trial-turning-table.png');

    // Reset clears the markers.
    await page.getByRole('button', { name: 'Reset' }).click();
    await expect(labels.filter({ hasText: /Tactical diameter/ })).toHaveCount(0);
  });

  test('zig-zag 10°/10° (Nomoto VLCC): overshoots with IMO limits', async ({ page }) => {
    test.setTimeout(120_000);
    await openApp(page);
    const panel = trials(page);
    await panel.getByLabel('Trial', { exact: true }).selectOption('zigzag');
    await panel.getByLabel('Zig-zag δ/ψ').selectOption('10/10');
    await page.getByLabel('Time acceleration').selectOption('100');
    await panel.getByRole('button', { name: 'Run trial' }).click();
    await expect(resultsTable(page)).toBeVisible({ timeout: 100_000 });
    const first = await rowCells(page, 'Trial results', 'First overshoot angle');
    const second = await rowCells(page, 'Trial results', 'Second overshoot angle');
    expect(first[0]).toMatch(/^\d+\.\d\d°$/);
    expect(Number.parseFloat(first[0])).toBeGreaterThan(0);
    expect(first[1]).toBe('≤ 20°'); // L/V = 320 m / 7.97 m/s = 40 s ≥ 30 s
    expect(['Pass', 'Fail']).toContain(first[2]);
    expect(second[1]).toBe('≤ 40°');
    expect(Number.parseFloat(second[0])).toBeGreaterThan(0);
    const m = await page.evaluate(() => window.__mts.trialResult()?.metrics);
    if (m?.trial !== 'zigzag') throw new Error('no zig-zag result');
    expect(first[0]).toBe(`${m.firstOvershootDeg!.toFixed(2)}°`);
    expect(first[2]).toBe(m.firstOvershootDeg! <= 20 ? 'Pass' : 'Fail');
    await expect(
      page.locator('#map .leaflet-tooltip').filter({ hasText: /^\d(nd|rd|th) execute, \d+ s$/ }),
    ).toHaveCount(4);
    await mapAnimationDone(page); // the map zooms to the trial when it ends
    await page.screenshot({ path: 'test-results/screens/trial-zigzag-page.png' });
    await shootTall(page, '#trials-details', 'test-results/screens/trial-zigzag-table.png');
  });

  test('ghost on: a Nomoto ship and an MMG KVLCC2 ghost, both take the same commands live', async ({
    page,
  }) => {
    await openApp(page);
    await page.getByLabel('Ghost: run the other model too').check();
    await expect(page.locator('#ghost-note')).toContainText('MMG KVLCC2');
    await fill(page, 'Rudder command (°)', 20);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('50');
    let s = await waitForSimTime(page, 30);
    expect(s.ships).toHaveLength(2);
    expect(s.ships[0].modelType).toBe('nomoto');
    expect(s.ships[1].modelType).toBe('mmg');
    expect(s.ships[1].name).toBe('Ghost: MMG KVLCC2');
    expect(s.ships[1].latDeg).toBeGreaterThan(22.2);
    expect(s.ships[1].rudderCommandDeg).toBe(20);
    // The form…
    await fill(page, 'Rudder command (°)', -15);
    await page.waitForFunction(
      () => Math.abs((window.__mts.snapshot()?.ships[1].rudderCommandDeg ?? 0) + 15) < 1e-9,
    );
    // …and the keyboard (midships, then one step to port).
    await page.getByRole('button', { name: 'Pause' }).focus();
    await page.keyboard.press('Digit0');
    await page.keyboard.press('ArrowLeft');
    // The snapshot is refreshed by the next frame that steps: poll, do not read it at once.
    await expect
      .poll(() => page.evaluate(() => window.__mts.snapshot()!.ships[0].rudderCommandDeg))
      .toBeLessThan(0);
    s = await snapshot(page);
    await page.waitForFunction(
      () => {
        const sh = window.__mts.snapshot()!.ships;
        return (
          sh[0].rudderCommandDeg === sh[1].rudderCommandDeg && Math.abs(sh[1].rudderCommandDeg + 15) > 1e-6
        );
      },
      undefined,
      { timeout: 5000 },
    );
    s = await waitForSimTime(page, s.tS + 60);
    expect(s.ships[1].rudderCommandDeg).toBe(s.ships[0].rudderCommandDeg);
    expect(await page.evaluate(() => window.__mts.chartPoints('heading', 1))).toBeGreaterThan(5);
    expect(await page.evaluate(() => window.__mts.map().trailVertexCount(1))).toBeGreaterThan(1);
    await page.screenshot({ path: 'test-results/screens/trial-ghost.png' });
  });

  test('K′/T′ fit of a recorded Nomoto run recovers K′ 1.4 and T′ 2.9 within 1 %', async ({ page }) => {
    await openApp(page);
    await fill(page, 'Rudder command (°)', 35);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('100');
    const s = await waitForSimTime(page, 150);
    await fill(page, 'Rudder command (°)', -20);
    await waitForSimTime(page, s.tS + 150);
    await page.getByRole('button', { name: 'Pause' }).click();
    await trials(page).getByRole('button', { name: 'Fit K′ and T′ to this run' }).click();
    const fit = page.getByRole('table', { name: 'K-T fit' });
    await expect(fit).toBeVisible();
    const k = Number((await rowCells(page, 'K-T fit', 'K′'))[0]);
    const t = Number((await rowCells(page, 'K-T fit', 'T′'))[0]);
    expect(Math.abs(k / 1.4 - 1)).toBeLessThan(0.01);
    expect(Math.abs(t / 2.9 - 1)).toBeLessThan(0.01);
    const f = await page.evaluate(() => window.__mts.ktFit()?.fit);
    expect(Math.abs(f!.kPrime / 1.4 - 1)).toBeLessThan(0.01);
    expect(Math.abs(f!.tPrime / 2.9 - 1)).toBeLessThan(0.01);
    await expect(page.getByRole('img', { name: /fitted K-T response/ })).toBeVisible();
    await shootTall(page, '#trials-details', 'test-results/screens/trial-kt-fit.png');
  });
});
