/**
 * Replay with a timeline (issue 12.6): a run recorded on the page replays with play/pause, speed
 * and a scrubber; a jump to any time gives the heading the CLI computes for the same file at that
 * time (`npm run -s simulate -- FILE --every 1`), forward and back. A 6-hour file: every jump
 * re-simulates from the nearest checkpoint and costs well under a second.
 */
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { fill, openApp, snapshot, waitForSimTime } from './page-helpers';
import { drivenVlccFile } from '../scenarioFiles';
import { TIMED } from './support/timed';

/** Ship `ship`'s heading at whole second `tS` from the CLI's track CSV of `file`. */
function cliHeadingDeg(file: string, tS: number, ship: string): number {
  const csv = execFileSync('npm', ['run', '-s', 'simulate', '--', file, '--every', '1'], {
    encoding: 'utf8',
    maxBuffer: 256 * 1024 * 1024,
  });
  const lines = csv.trim().split('\n');
  const head = lines[0].split(',');
  const t = head.indexOf('t_s');
  const name = head.indexOf('ship');
  const heading = head.indexOf('heading_deg');
  const row = lines
    .slice(1)
    .map((l) => l.split(','))
    .find((r) => r[name] === ship && Math.abs(Number(r[t]) - tS) < 1e-6);
  if (!row) throw new Error(`no CLI row for ${ship} at t = ${tS}`);
  return Number(row[heading]);
}

const angleDiff = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);
const replayTime = (page: Page) => page.getByLabel('Replay time');
const replayButton = (page: Page, name: string) =>
  page.getByRole('region', { name: 'Replay' }).getByRole('button', { name, exact: true });

async function jumpTo(page: Page, tS: number): Promise<{ ms: number; steps: number }> {
  await replayTime(page).fill(String(tS));
  await expect.poll(async () => (await snapshot(page)).tS).toBeCloseTo(tS, 6);
  const s = await page.evaluate(() => window.__mts.replay());
  return { ms: s.lastJumpMs, steps: s.lastJumpSteps };
}

test('a recorded run replays on a timeline: a jump to any time matches the CLI', async ({
  page,
}, testInfo) => {
  test.setTimeout(180_000);
  await openApp(page);
  await fill(page, 'Rudder command (°)', 5);
  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByLabel('Time acceleration').selectOption('10');
  await waitForSimTime(page, 20);
  await fill(page, 'Rudder command (°)', -20);
  await waitForSimTime(page, 60);
  await fill(page, 'Rudder command (°)', 15);
  await waitForSimTime(page, 70);
  // One telegraph notch astern (S): Half Ahead — the replay drives engine orders too.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('KeyS');
  await expect.poll(async () => (await snapshot(page)).ships[0].engineOrder).toBe('half_ahead');
  await waitForSimTime(page, 130);
  await page.getByRole('button', { name: 'Pause' }).click();
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save scenario' }).click();
  const file = testInfo.outputPath('recorded-run.json');
  await (await download).saveAs(file);

  await replayButton(page, 'Replay run').click();
  // The run itself is kept one Undo away; the replay holds the helm.
  await expect(page.getByText(/Replay: your run at t = \d+\.\d s is kept/)).toBeVisible();
  await expect(page.getByLabel('Active input source')).toHaveText(
    'replay: keyboard and controller steering off',
  );
  await expect(page.locator('#replay-indexed')).toHaveText(/Timeline ready/);
  const ship = (await snapshot(page)).ships[0].name;

  const forward = await jumpTo(page, 95);
  const at95 = await snapshot(page);
  expect(at95.ships[0].engineOrder).toBe('half_ahead');
  // While the replay plays the recorded orders, the telegraph keys give none.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('KeyW');
  await expect(page.getByText(/the replay plays the recorded orders/)).toBeVisible();
  expect((await snapshot(page)).ships[0].engineOrder).toBe('half_ahead');
  const cli95 = cliHeadingDeg(file, 95, ship);
  console.log(
    `t = 95 s: page ${at95.ships[0].headingDeg}° vs CLI ${cli95}° (jump ${forward.ms.toFixed(1)} ms)`,
  );
  expect(angleDiff(at95.ships[0].headingDeg, cli95)).toBeLessThan(0.01);
  await expect(page.locator('#replay-time')).toHaveText(/^t = 95\.0 s of 1\d\d\.\d s$/);

  // Play on at ×50, pause, then jump back.
  await page.getByLabel('Replay speed').selectOption('50');
  await replayButton(page, 'Play').click();
  await waitForSimTime(page, 110);
  await replayButton(page, 'Pause').click();
  await expect(replayButton(page, 'Play')).toBeVisible();
  const back = await jumpTo(page, 37);
  const at37 = await snapshot(page);
  expect(at37.ships[0].engineOrder).toBe('full_ahead');
  const cli37 = cliHeadingDeg(file, 37, ship);
  console.log(
    `t = 37 s: page ${at37.ships[0].headingDeg}° vs CLI ${cli37}° (jump back ${back.ms.toFixed(1)} ms)`,
  );
  expect(angleDiff(at37.ships[0].headingDeg, cli37)).toBeLessThan(0.01);
  // The turn to port after t = 20 s shows: not what the first command alone would give.
  expect(angleDiff(at37.ships[0].headingDeg, at95.ships[0].headingDeg)).toBeGreaterThan(1);
  await page.screenshot({ path: 'test-results/screens/replay-timeline.png' });

  // Played to the end, it pauses there; Close replay leaves the ship where it is, yours again.
  await replayButton(page, 'Play').click();
  // The panel shows Pause while it plays (its label follows the run a few times a second): only
  // then does a Play again mean the end was reached, not a label not yet updated.
  await expect(replayButton(page, 'Pause')).toBeVisible();
  await page.getByLabel('Replay speed').selectOption('100');
  await expect(replayButton(page, 'Play')).toBeVisible({ timeout: 30_000 });
  const end = await snapshot(page);
  expect(end.tS).toBeGreaterThan(129);
  await replayButton(page, 'Close replay').click();
  await expect(page.getByLabel('Active input source')).not.toContainText('replay');
  await expect(replayButton(page, 'Replay run')).toBeVisible();
});

test(
  'a 6-hour file: every jump re-simulates from the nearest checkpoint, in well under a second',
  TIMED,
  async ({ page }, testInfo) => {
    test.setTimeout(240_000);
    const hours = 6;
    const file = testInfo.outputPath('six-hours.json');
    writeFileSync(
      file,
      // one driven VLCC, a rudder command every 20 min (bench/checkpoint.ts times the same file)
      JSON.stringify(drivenVlccFile(hours, 'Six hours')),
    );
    await openApp(page);
    await page.locator('input[type=file]').setInputFiles(file);
    await expect(page.getByText(/Loaded "Six hours"/)).toBeVisible();
    await replayButton(page, 'Replay run').click();
    await expect(page.locator('#replay-indexed')).toHaveText(/Timeline ready/, { timeout: 120_000 });
    const stats = await page.evaluate(() => window.__mts.replay());
    const figures = [
      `indexed ${hours} h in ${stats.indexMs.toFixed(0)} ms of slices, ${stats.checkpoints} checkpoints`,
    ];
    const jumps = [5 * 3600 + 3570, 3600 + 180, 3 * 3600 + 1830, 21599, 12];
    const costs: number[] = [];
    for (const t of jumps) {
      const j = await jumpTo(page, t);
      costs.push(j.ms);
      expect(j.steps).toBeLessThanOrEqual(300 / 0.05);
      figures.push(`jump to ${t} s: ${j.ms.toFixed(1)} ms (${j.steps} steps re-simulated)`);
    }
    const t = 3 * 3600 + 1830;
    await jumpTo(page, t);
    const s = await snapshot(page);
    const cli = cliHeadingDeg(file, t, 'VLCC');
    figures.push(`at ${t} s: page ${s.ships[0].headingDeg}° vs CLI ${cli}°`);
    console.log(figures.join('\n'));
    expect(angleDiff(s.ships[0].headingDeg, cli)).toBeLessThan(0.01);
    for (const ms of costs) expect(ms).toBeLessThan(1000);
    await page.screenshot({ path: 'test-results/screens/replay-timeline-6h.png' });
  },
);
