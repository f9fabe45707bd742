/**
 * Reload restores the run in constant time (issue 13.2): the page saves an exact checkpoint with
 * the run (sim/packed/), so a reload builds the world and puts it into that state
 * instead of re-simulating from t = 0. Two run lengths (2 h and 6 h simulated): the old replay
 * grows with the length, the checkpoint restore does not; both give the same bits. And the
 * page's own autopilot (mode, route, inner state) comes back with the run.
 */
import { readFile } from 'node:fs/promises';
import { expect, test, type Page } from '@playwright/test';
import { fillHandyShip, nextFrames, openApp, snapshot, waitForSimTime } from './page-helpers';
import { reloadAndRestore } from './support/restore';
import { TIMED } from './support/timed';

/** Where a tab's session is in localStorage: this prefix and the tab's id. */
const TAB_PREFIX = 'mts.session.v1.tab.';

/** The run so far as Save scenario writes it. */
async function savedScenario(page: Page): Promise<unknown> {
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save scenario' }).click();
  const text = await readFile((await (await download).path())!, 'utf8');
  return JSON.parse(text);
}

/** Polls until the page has written a checkpoint of step `steps` to IndexedDB (it saves every 2 s). */
async function checkpointWritten(page: Page, steps: number): Promise<void> {
  await expect
    .poll(() => page.evaluate(() => window.__mts.sessionSave().writtenStepCount), { timeout: 60_000 })
    .toBe(steps);
}

/**
 * The run's session rewritten as a long run in localStorage (no checkpoint: the old way, replayed
 * from t = 0), handed to the next page load (the page itself saves its session every 2 s and on leaving).
 */
async function longSession(page: Page, hours: number, scenario: unknown): Promise<void> {
  await page.evaluate(
    ({ hours, scenario }) => {
      const s = JSON.parse(localStorage.getItem(window.__mts.sessionSave().localKey)!);
      delete s.stored;
      const sc = scenario as { dtS: number; durationS: number; ships: { rudderCommands: unknown[] }[] };
      const steps = Math.round((hours * 3600) / sc.dtS);
      // A driven run: a rudder command every 20 min, alternating.
      sc.ships[0].rudderCommands = Array.from({ length: hours * 3 }, (_, k) => ({
        atS: k * 1200,
        deg: k % 2 ? -10 : 15,
      }));
      sc.durationS = steps * sc.dtS;
      s.run = { scenario: sc, stepCount: steps };
      sessionStorage.setItem('inject-session', JSON.stringify(s));
    },
    { hours, scenario },
  );
}

test(
  'a reload restores a long run from its checkpoint in constant time, exactly',
  TIMED,
  async ({ page }) => {
    test.setTimeout(300_000);
    await page.addInitScript((prefix) => {
      const s = sessionStorage.getItem('inject-session');
      if (s) {
        // this tab's session (its id is kept in sessionStorage across the reload)
        localStorage.setItem(`${prefix}${sessionStorage.getItem('mts.tab.v1')}`, s);
        sessionStorage.removeItem('inject-session');
      }
    }, TAB_PREFIX);
    await openApp(page);
    await page.getByRole('button', { name: 'Start' }).click();
    await waitForSimTime(page, 1);
    await page.getByRole('button', { name: 'Pause' }).click();
    const paused = await snapshot(page);
    await checkpointWritten(page, paused.stepCount);
    // In IndexedDB; localStorage holds only a pointer to it.
    expect(
      await page.evaluate(() => JSON.parse(localStorage.getItem(window.__mts.sessionSave().localKey)!).run),
    ).toBeUndefined();
    const scenario = await savedScenario(page);
    const figures: string[] = [];
    const restored: number[] = [];
    for (const hours of [2, 6]) {
      await longSession(page, hours, scenario);
      const replay = await reloadAndRestore(page);
      expect(replay.fromCheckpoint).toBe(false);
      const byReplay = await snapshot(page);
      expect(byReplay.tS).toBeCloseTo(hours * 3600, 6);
      // The page saves the session (with its checkpoint, in IndexedDB) every 2 s.
      await checkpointWritten(page, byReplay.stepCount);
      const size = await page.evaluate(
        () => localStorage.getItem(window.__mts.sessionSave().localKey)!.length,
      );
      const fromCheckpoint = await reloadAndRestore(page);
      expect(fromCheckpoint.fromCheckpoint).toBe(true);
      expect(fromCheckpoint.readMs).toBeGreaterThan(0);
      expect(fromCheckpoint.replayedSteps).toBe(0);
      const byCheckpoint = await snapshot(page);
      // The same bits as the full replay.
      expect(byCheckpoint.stepCount).toBe(byReplay.stepCount);
      expect(byCheckpoint.ships[0].headingDeg).toBe(byReplay.ships[0].headingDeg);
      expect(byCheckpoint.ships[0].latDeg).toBe(byReplay.ships[0].latDeg);
      expect(byCheckpoint.ships[0].lngDeg).toBe(byReplay.ships[0].lngDeg);
      expect(byCheckpoint.ships[0].rotDegPerS).toBe(byReplay.ships[0].rotDegPerS);
      expect(fromCheckpoint.ms).toBeLessThan(2000);
      restored.push(fromCheckpoint.ms);
      figures.push(
        `${hours} h run: replay from t = 0 ${replay.ms.toFixed(0)} ms, from the checkpoint ${fromCheckpoint.ms.toFixed(1)} ms ` +
          `+ ${fromCheckpoint.readMs!.toFixed(1)} ms reading it from IndexedDB ` +
          `(restored ${fromCheckpoint.atMs.toFixed(0)} ms after navigation start; localStorage ${size} chars)`,
      );
    }
    console.log(figures.join('\n'));
    await page.screenshot({ path: 'test-results/screens/restore-checkpoint-6h.png' });
    // Resume goes on from the restored state.
    await page.getByRole('button', { name: 'Resume' }).click();
    await waitForSimTime(page, 6 * 3600 + 1);
  },
);

const status = (page: Page) => page.locator('#autopilot-status');
const panelButton = (page: Page, name: string) =>
  page.getByRole('region', { name: 'Autopilot' }).getByRole('button', { name, exact: true });

test('the own autopilot comes back with the run: its route, where it was on it, and the helm', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openApp(page);
  await fillHandyShip(page);
  await page.getByRole('button', { name: 'Start' }).click();
  const map = page.locator('#map');
  await expect.poll(() => page.evaluate(() => window.__mts.map().shipScreenPoint(0))).not.toBeNull();
  const p0 = (await page.evaluate(() => window.__mts.map().shipScreenPoint(0)))!;
  await panelButton(page, 'Draw route').click();
  const box = (await map.boundingBox())!;
  const wp1 = { x: p0.x, y: Math.max(30, p0.y - 0.4 * box.height) };
  await map.click({ position: wp1 });
  await map.click({ position: { x: Math.min(box.width - 30, wp1.x + 0.4 * box.width), y: wp1.y } });
  await panelButton(page, 'Stop drawing').click();
  await panelButton(page, 'Follow route').click();
  await expect(status(page)).toContainText('Route: to waypoint 1 of 2');
  await page.getByLabel('Time acceleration').selectOption('10');
  await waitForSimTime(page, 40);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Resume' })).toBeVisible();
  const before = await snapshot(page);
  await expect(status(page)).toContainText('Route: to waypoint 1 of 2');
  // The panel refreshes every 250 ms: read it once it shows the paused state (it stops changing
  // over 18 frames, at least 300 ms).
  await expect
    .poll(async () => {
      const t = await status(page).textContent();
      await nextFrames(page, 18);
      return t === (await status(page).textContent());
    })
    .toBe(true);
  const statusBefore = await status(page).textContent();
  await checkpointWritten(page, before.stepCount);

  const info = await reloadAndRestore(page);
  expect(info.fromCheckpoint).toBe(true);
  const after = await snapshot(page);
  expect(after.stepCount).toBe(before.stepCount);
  expect(after.ships[0].headingDeg).toBe(before.ships[0].headingDeg);
  expect(after.ships[0].latDeg).toBe(before.ships[0].latDeg);
  expect(after.ships[0].rudderCommandDeg).toBe(before.ships[0].rudderCommandDeg);
  // The panel says the same, the route is drawn again, and the autopilot holds the helm.
  await expect(status(page)).toHaveText(statusBefore!);
  await expect(page.locator('#autopilot-route')).toContainText('Route: 2 waypoints');
  await expect(map.getByText('WP2', { exact: true })).toHaveCount(1);
  await expect(page.getByLabel('Active input source')).toHaveText(
    'autopilot: keyboard and controller steering off',
  );
  await page.screenshot({ path: 'test-results/screens/restore-autopilot-route.png' });
  // It steers on along the route after Resume.
  await page.getByRole('button', { name: 'Resume' }).click();
  await page.getByLabel('Time acceleration').selectOption('100');
  await expect(status(page)).toContainText('Route: to waypoint 2 of 2', { timeout: 60_000 });
});

test('the engine order and the environment come back with the run', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page);
  await page.getByLabel('Current set (° to)').fill('90');
  await page.getByLabel('Current drift (kn)').fill('2');
  await page.getByRole('button', { name: 'Apply environment' }).click();
  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByLabel('Time acceleration').selectOption('10');
  await waitForSimTime(page, 20);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('KeyS');
  await expect.poll(async () => (await snapshot(page)).ships[0].engineOrder).toBe('half_ahead');
  await waitForSimTime(page, 50);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Resume' })).toBeVisible();
  const before = await snapshot(page);
  await checkpointWritten(page, before.stepCount);
  const info = await reloadAndRestore(page);
  expect(info.fromCheckpoint).toBe(true);
  const after = await snapshot(page);
  expect(after.stepCount).toBe(before.stepCount);
  expect(after.ships[0].engineOrder).toBe('half_ahead');
  expect(after.ships[0].speedKn).toBe(before.ships[0].speedKn);
  expect(after.ships[0].latDeg).toBe(before.ships[0].latDeg);
  expect(after.ships[0].lngDeg).toBe(before.ships[0].lngDeg);
  expect(after.ships[0].sogKn).toBe(before.ships[0].sogKn);
  await expect(page.getByRole('button', { name: 'Half Ahead', exact: true })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(page.getByLabel('Current drift (kn)')).toHaveValue('2');
  await page.screenshot({ path: 'test-results/screens/restore-engine-environment.png' });
});
