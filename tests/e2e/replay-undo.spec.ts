/**
 * Nothing lost, exact everywhere (issue 13 items 2 and 7): a driven run is saved, Reset keeps it
 * one Undo away, and the saved file loaded on the page replays every rudder command exactly as the
 * CLI does — the page's heading against `npm run simulate` on the same file at the same time.
 */
import { expect, test } from '@playwright/test';
import { fill, openApp, snapshot, waitForSimTime } from './page-helpers';
import { cliRowAt } from './support/cli';

/** Ship 0's heading at `tS` in the CLI's track CSV of `file` (one row per step). */
const cliHeadingDeg = (file: string, tS: number): number => Number(cliRowAt(file, tS)[6]);

test('a driven run: Reset keeps it one Undo away; saved and loaded again it replays as the CLI does', async ({
  page,
}, testInfo) => {
  test.setTimeout(180_000);
  await openApp(page);
  await fill(page, 'Rudder command (°)', 0);
  await page.getByRole('button', { name: 'Start' }).click();
  // Driven at ×50: the file records each command at the time it was given, whatever that is.
  await page.getByLabel('Time acceleration').selectOption('50');
  await waitForSimTime(page, 30);
  await fill(page, 'Rudder command (°)', -20);
  await waitForSimTime(page, 80);
  await fill(page, 'Rudder command (°)', 10);
  await waitForSimTime(page, 150);
  await page.getByRole('button', { name: 'Pause' }).click();
  const driven = await snapshot(page);
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save scenario' }).click();
  const file = testInfo.outputPath('driven-run.json');
  await (await download).saveAs(file);

  // Reset asks nothing but keeps the run: Undo brings it back, paused where it was.
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => page.evaluate(() => window.__mts.state())).toBe('idle');
  await expect(page.getByText(/Reset: your run at t = \d+\.\d s is kept/)).toBeVisible();
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(() => page.evaluate(() => window.__mts.state())).toBe('paused');
  const back = await snapshot(page);
  expect(back.stepCount).toBe(driven.stepCount);
  expect(back.ships[0].headingDeg).toBe(driven.ships[0].headingDeg);

  // Load the saved file over the (paused) run: the run is kept for Undo again; Start replays the file.
  await page.locator('input[type=file]').setInputFiles(file);
  await expect(page.getByText(/later rudder command\(s\) replay/)).toBeVisible();
  await expect(page.getByText(/Load scenario: your run at t = \d+\.\d s is kept/)).toBeVisible();
  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByLabel('Time acceleration').selectOption('50');
  await waitForSimTime(page, 120);
  await page.getByRole('button', { name: 'Pause' }).click();
  const replay = await snapshot(page);
  const cli = cliHeadingDeg(file, replay.tS);
  const diff = Math.abs(((replay.ships[0].headingDeg - cli + 540) % 360) - 180);
  console.log(`page ${replay.ships[0].headingDeg}° vs CLI ${cli}° at t = ${replay.tS} s`);
  expect(diff).toBeLessThan(0.01);
  // The replay turned as driven (port, then starboard), not as the first command alone would.
  expect(Math.abs(replay.ships[0].headingDeg - 0)).toBeGreaterThan(1);
  await page.screenshot({ path: 'test-results/screens/replay-loaded-run.png' });
});
