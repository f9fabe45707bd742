/**
 * Two tabs of the page in one browser: each keeps its own run across reloads, no tab's save
 * overwrites another's, and a fresh tab lists the stored runs to resume ("Stored runs"). A stored
 * run of an earlier build (one session for the whole browser) is restored by the first tab opened.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { openApp } from './page-helpers';
import { loadScenario } from './support/scenarioFile';

const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));
const own = example.ships[0];
/** Tab B's file: two ships on water off Chittagong. */
const TAB_B = {
  ...example,
  name: 'Tab B',
  ships: [
    { ...own, name: 'B1' },
    { ...own, name: 'B2', start: { ...own.start, lngDeg: own.start.lngDeg - 0.02 } },
  ],
};

const shipNames = (page: Page) =>
  page.evaluate(() => window.__mts.snapshot()?.ships.map((s) => s.name) ?? null);
const start = (page: Page) => page.getByRole('button', { name: 'Start', exact: true }).click();

/** Waits until the page's run at t ≥ `tS` is in IndexedDB (a save after that time). */
async function runSaved(page: Page, tS: number): Promise<void> {
  await page.waitForFunction((t) => (window.__mts.snapshot()?.tS ?? 0) >= t, tS);
  const steps = await page.evaluate(() => window.__mts.snapshot()?.stepCount ?? 0);
  await expect
    .poll(() => page.evaluate(() => window.__mts.sessionSave().writtenStepCount ?? 0), { timeout: 30_000 })
    .toBeGreaterThanOrEqual(steps);
}

/** Reloads `page` and waits for its run to be back; returns its ships' names. */
async function reloadRestored(page: Page): Promise<string[] | null> {
  await page.reload();
  await expect(page.locator('#notice')).toContainText('Restored your run at t =', { timeout: 30_000 });
  return shipNames(page);
}

test('two tabs keep their own runs through reloads; a fresh tab lists both and resumes the one picked', async ({
  context,
}) => {
  test.setTimeout(120_000);
  const a = await context.newPage();
  await openApp(a);
  await start(a);
  await runSaved(a, 2);

  const b = await context.newPage();
  await b.goto('/');
  // B is a fresh tab: it does not take A's run, it offers it
  const offerB = b.getByRole('region', { name: 'Stored runs' });
  await expect(offerB).toContainText('Runs kept by other tabs (1)');
  expect(await shipNames(b)).toBeNull();
  await loadScenario(b, TAB_B, 'b.json');
  await expect(b.locator('#notice')).toContainText('Loaded "Tab B": 2 ship(s)');
  await start(b);
  await expect(offerB).toBeHidden();
  await runSaved(b, 2);
  await runSaved(a, 4); // A saves again after B's saves

  expect(await reloadRestored(a)).toEqual(['Own ship']);
  await runSaved(a, 1);
  expect(await reloadRestored(b)).toEqual(['B1', 'B2']);
  await expect(b.locator('#error-banner')).toBeEmpty();
  expect(await reloadRestored(a)).toEqual(['Own ship']);

  // a fresh tab: both runs offered; it resumes B's, and B keeps its own
  const c = await context.newPage();
  await c.goto('/');
  const offer = c.getByRole('region', { name: 'Stored runs' });
  await expect(offer).toContainText('Runs kept by other tabs (2)');
  await expect(offer.getByRole('listitem')).toHaveCount(2);
  await offer
    .getByRole('listitem')
    .filter({ hasText: 'Run of "B1" at t =' })
    .getByRole('button', { name: 'Resume' })
    .click();
  await expect(c.locator('#notice')).toContainText('Resumed the run at t =');
  expect(await shipNames(c)).toEqual(['B1', 'B2']);
  await runSaved(c, 0);
  expect(await reloadRestored(c)).toEqual(['B1', 'B2']);
  expect(await reloadRestored(b)).toEqual(['B1', 'B2']);
  expect(await reloadRestored(a)).toEqual(['Own ship']);
});

test("an earlier build's one stored session is restored by the first tab opened after the upgrade", async ({
  context,
}) => {
  test.setTimeout(90_000);
  const a = await context.newPage();
  await openApp(a);
  await loadScenario(a, TAB_B, 'b.json');
  await expect(a.locator('#notice')).toContainText('Loaded "Tab B": 2 ship(s)');
  await start(a);
  await runSaved(a, 2);
  await a.getByRole('button', { name: 'Pause' }).click();
  const tS = await a.evaluate(() => window.__mts.snapshot()!.tS);
  await runSaved(a, tS);
  await a.close();
  // As the earlier build left it: one session under 'mts.session.v1', no tab's
  await context.addInitScript(() => {
    if (localStorage.getItem('upgraded')) return;
    localStorage.setItem('upgraded', '1');
    for (const k of Object.keys(localStorage))
      if (k.startsWith('mts.session.v1.tab.')) {
        localStorage.setItem('mts.session.v1', localStorage.getItem(k)!);
        localStorage.removeItem(k);
      }
  });
  const b = await context.newPage();
  await b.goto('/');
  await expect(b.locator('#notice')).toContainText(`Restored your run at t = ${tS.toFixed(1)} s`, {
    timeout: 30_000,
  });
  expect(await shipNames(b)).toEqual(['B1', 'B2']);
  expect(await b.evaluate(() => localStorage.getItem('mts.session.v1'))).toBeNull();
  // its first checkpoint written under this page's key before the reload (a reload just after a
  // restore can name a checkpoint whose write the unload cut short, a race of its own)
  await runSaved(b, tS);
  expect(await reloadRestored(b)).toEqual(['B1', 'B2']);
});
