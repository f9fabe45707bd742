/**
 * The run kept one Undo away survives a reload: after Reset, or a file loaded over a run, the
 * reloaded page offers it again and Undo brings it back exactly where it was. A Start (which takes
 * the offer away) leaves nothing to offer after a reload.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { openApp, snapshot, waitForSimTime } from './page-helpers';
import { loadScenario } from './support/scenarioFile';

const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));
const FILE = { ...example, name: 'Loaded over', ships: [{ ...example.ships[0], name: 'From file' }] };

const undoBar = (page: Page) => page.locator('.undo-bar');
const shipNames = (page: Page) =>
  page.evaluate(() => window.__mts.snapshot()?.ships.map((s) => s.name) ?? null);

/** Runs the form's ship to t ≥ 3 s, paused; returns where it was. */
async function runPaused(page: Page) {
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await waitForSimTime(page, 3);
  await page.getByRole('button', { name: 'Pause' }).click();
  return snapshot(page);
}

/** Waits for the kept run's checkpoint to be written, then reloads. */
async function reloadAfterKeptWritten(page: Page, written: number): Promise<void> {
  await expect
    .poll(() => page.evaluate(() => window.__mts.sessionSave().keptWritten), { timeout: 30_000 })
    .toBeGreaterThanOrEqual(written);
  await page.reload();
  await expect(page.locator('.leaflet-container')).toBeVisible();
}

test('Reset, then a reload: the kept run is offered again and Undo brings it back exactly', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await openApp(page);
  const before = await runPaused(page);
  await page.getByRole('button', { name: 'Reset' }).click();
  const said = `Reset: your run at t = ${before.tS.toFixed(1)} s is kept.`;
  await expect(undoBar(page)).toContainText(said);
  await reloadAfterKeptWritten(page, 1);
  await expect(undoBar(page)).toContainText(said, { timeout: 30_000 });
  expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
  // and through a second reload too
  await reloadAfterKeptWritten(page, 1);
  await expect(undoBar(page)).toContainText(said, { timeout: 30_000 });
  await undoBar(page).getByRole('button', { name: 'Undo' }).click();
  await expect(page.locator('#notice')).toContainText(`Your run is back at t = ${before.tS.toFixed(1)} s`);
  const back = await snapshot(page);
  expect(back.stepCount).toBe(before.stepCount);
  expect(back.ships[0].headingDeg).toBe(before.ships[0].headingDeg);
  expect(back.ships[0].latDeg).toBe(before.ships[0].latDeg);
  // brought back: after a reload the run is restored, and nothing is offered
  await expect
    .poll(() => page.evaluate(() => window.__mts.sessionSave().writtenStepCount), { timeout: 30_000 })
    .toBe(before.stepCount);
  await page.reload();
  await expect(page.locator('#notice')).toContainText('Restored your run at t =', { timeout: 30_000 });
  await expect(undoBar(page)).toBeHidden();
});

test('a file loaded over a run, then a reload: the run it replaced is one Undo away', async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page);
  const before = await runPaused(page);
  await loadScenario(page, FILE, 'over.json');
  await expect(page.locator('#notice')).toContainText('Loaded "Loaded over"');
  await expect(undoBar(page)).toContainText('Load scenario: your run at t =');
  await reloadAfterKeptWritten(page, 1);
  await expect(undoBar(page)).toContainText(
    `Load scenario: your run at t = ${before.tS.toFixed(1)} s is kept.`,
    {
      timeout: 30_000,
    },
  );
  await undoBar(page).getByRole('button', { name: 'Undo' }).click();
  const back = await snapshot(page);
  expect(back.stepCount).toBe(before.stepCount);
  expect(await shipNames(page)).toEqual(['Own ship']);
});

test('Reset, then Start: the kept run is no longer on offer, after a reload neither', async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page);
  await runPaused(page);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(undoBar(page)).toContainText('Reset: your run at t =');
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await expect(undoBar(page)).toBeHidden();
  await waitForSimTime(page, 1);
  const steps = await page.evaluate(() => window.__mts.snapshot()!.stepCount);
  await expect
    .poll(() => page.evaluate(() => window.__mts.sessionSave().writtenStepCount ?? 0), { timeout: 30_000 })
    .toBeGreaterThanOrEqual(steps);
  await page.reload();
  await expect(page.locator('#notice')).toContainText('Restored your run at t =', { timeout: 30_000 });
  await expect(undoBar(page)).toBeHidden();
});
