import { expect, test, type Page } from '@playwright/test';
import { nextFrames } from './page-helpers';

import {
  G29_ID,
  connectPad,
  expectCommand,
  installFakeGamepads,
  panelCommand,
  screenshot,
  setAxis,
  ship,
  start,
  tapButton,
  unplugPad,
} from './steering-gamepad-emulation';

/** Wheel on axis 0 resting off-centre at 0.06; pedals on axes 1–2 resting at +1/−1; 25 buttons. */
const WHEEL = { index: 0, id: G29_ID, mapping: '' as const, axes: [0.06, 1, -1, 0], buttonCount: 25 };

async function mapAndCalibrate(page: Page): Promise<void> {
  const panel = page.locator('#controls');
  await expect(panel.getByLabel('Connected controllers')).toContainText('G29 Driving Force Racing Wheel');
  await expect(panel.getByLabel('Connected controllers')).toContainText('no standard mapping');
  await expect(panel.getByLabel('Rudder axis', { exact: true })).toHaveText('not mapped');
  // The raw axes are live before anything is mapped.
  await expect(panel.locator('[data-axis="0"]')).toHaveText('0.060');
  await expect(panel.locator('[data-axis="1"]')).toHaveText('1.000');
  await expect(panel.locator('[data-axis="2"]')).toHaveText('-1.000');

  // "Move the control you want to use": turning the wheel picks axis 0 (the pedals stay put).
  await panel.getByRole('button', { name: 'Map rudder axis' }).click();
  await expect(panel.getByRole('status').filter({ hasText: 'Move the control' })).toBeVisible();
  await setAxis(page, 0, 0, 0.7);
  await expect(panel.getByLabel('Rudder axis', { exact: true })).toHaveText('axis 0');
  await setAxis(page, 0, 0, 0.06);

  // Calibration wizard: fully left → fully right → centre, each confirmed.
  await panel.getByRole('button', { name: 'Calibrate…' }).click();
  const wizard = panel.getByRole('group', { name: 'Calibration wizard' });
  await expect(wizard).toContainText('fully LEFT');
  await setAxis(page, 0, 0, -0.88);
  await expect(wizard).toContainText('now: -0.880');
  await setAxis(page, 0, 0, -0.6); // eases off to reach the mouse: the farthest point still counts
  await expect(wizard).toContainText('now: -0.600');
  await wizard.getByRole('button', { name: 'Confirm' }).click();
  await expect(wizard).toContainText('fully RIGHT');
  await setAxis(page, 0, 0, 1);
  await expect(wizard).toContainText('now: 1.000');
  await setAxis(page, 0, 0, 0.8);
  await expect(wizard).toContainText('now: 0.800');
  await screenshot(page, 'wheel-calibration-step2');
  await wizard.getByRole('button', { name: 'Confirm' }).click();
  await expect(wizard).toContainText('CENTRE');
  await setAxis(page, 0, 0, 0.06);
  await expect(wizard).toContainText('now: 0.060');
  await wizard.getByRole('button', { name: 'Confirm' }).click();
  await expect(wizard).toBeHidden();
  await expect(panel.getByLabel('Calibration', { exact: true })).toHaveText(
    'left -0.880, centre 0.060, right 1.000',
  );

  // A midships button, mapped by pressing it.
  await panel.getByRole('button', { name: 'Map midships button' }).click();
  await tapButton(page, 0, 3);
  await expect(panel.getByLabel('Midships button')).toHaveText('button 3');
}

test.describe('steering wheel without a standard mapping', () => {
  test('mapped and calibrated in the page, steers to starboard and back, unplugged and plugged back', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    await installFakeGamepads(page);
    await page.goto('/');
    await start(page);
    await connectPad(page, WHEEL);
    await mapAndCalibrate(page);
    await expectCommand(page, 0); // calibrated centre at rest = midships
    await screenshot(page, 'wheel-mapped-calibrated');

    // Dead zone 10 %: a wheel a little off its rest holds the rudder at 0.
    const dz = page.getByLabel('Dead zone (%)');
    await dz.fill('10');
    await dz.press('Enter');
    await setAxis(page, 0, 0, 0.12); // (0.12 − 0.06)/0.94 = 6 % < 10 %
    await nextFrames(page, 18);
    await expectCommand(page, 0);
    await setAxis(page, 0, 0, -0.1); // (0.16/0.94) = 17 % → just outside
    await expectCommand(page, -2.7); // −(0.1702 − 0.1)/0.9 × 35 = −2.73
    await setAxis(page, 0, 0, 0.06);
    await expectCommand(page, 0);

    // Faster time so the turn shows within seconds (keyboard ] is time acceleration up).
    // (Leave the dead-zone field first: keys typed into a field never reach the simulator.)
    await page.getByRole('heading', { name: 'Controls', exact: true }).click();
    for (let i = 0; i < 6; i++) await page.keyboard.press('BracketRight');

    // To starboard: full right wheel = +35°; the ship turns to starboard.
    await setAxis(page, 0, 0, 1);
    await expectCommand(page, 35);
    await expect(page.getByLabel('Active input source')).toHaveText(
      'Controller: G29 Driving Force Racing Wheel',
    );
    await expect.poll(async () => (await ship(page))!.rudderDeg, { timeout: 20_000 }).toBeGreaterThan(10);
    await expect.poll(async () => (await ship(page))!.rotDegPerS, { timeout: 20_000 }).toBeGreaterThan(0.02);
    const h1 = (await ship(page))!.headingDeg;
    await expect
      .poll(async () => (await ship(page))!.headingDeg, { timeout: 20_000 })
      .toBeGreaterThan(h1 + 1);

    // And back: wheel to the left of centre, the rudder goes to port and the turn unwinds.
    await setAxis(page, 0, 0, -0.41); // half left → −0.5 → dead zone → −(0.4/0.9)·35 = −15.6°
    await expectCommand(page, -15.6);
    await expect.poll(async () => (await ship(page))!.rudderDeg, { timeout: 30_000 }).toBeLessThan(-5);
    const rotAtPort = (await ship(page))!.rotDegPerS;
    await expect
      .poll(async () => (await ship(page))!.rotDegPerS, { timeout: 30_000 })
      .toBeLessThan(rotAtPort - 0.02);

    // Midships button on the wheel.
    await tapButton(page, 0, 3);
    await expectCommand(page, 0);
    await setAxis(page, 0, 0, 0.53); // half right → 0.5 → (0.4/0.9)·35 = 15.6°
    await expectCommand(page, 15.6);

    // Unplugged mid-run: the ship keeps the last command, the banner says so, the keyboard steers.
    await unplugPad(page, 0);
    const banner = page.getByRole('alert');
    await expect(banner).toContainText(
      'G29 Driving Force Racing Wheel disconnected — rudder held at 15.6°; keyboard still steers',
    );
    await expect(page.getByLabel('Connected controllers')).not.toContainText('G29');
    const t0 = (await ship(page))!.tS;
    await nextFrames(page, 30);
    await expectCommand(page, 15.6);
    await expect.poll(async () => (await ship(page))!.tS).toBeGreaterThan(t0); // the ship goes on
    await expect.poll(async () => (await ship(page))!.rudderDeg, { timeout: 30_000 }).toBeGreaterThan(14);
    await expect(page.getByLabel('Active input source')).toHaveText('Keyboard (controller disconnected)');
    await screenshot(page, 'wheel-unplugged-banner');
    await page.keyboard.press('ArrowLeft');
    await expectCommand(page, 10.6);

    // Plugged back in: it steers again, no reload, the banner goes.
    await connectPad(page, { ...WHEEL, axes: [0.06, 1, -1, 0] });
    await expect(banner).toBeHidden();
    await expectCommand(page, 0); // follow-up: the wheel at centre
    await setAxis(page, 0, 0, 1);
    await expectCommand(page, 35);
    await screenshot(page, 'wheel-reconnected');
  });

  test('the mapping and calibration are remembered per controller id after a reload', async ({ page }) => {
    await installFakeGamepads(page);
    await page.goto('/');
    await connectPad(page, WHEEL);
    await mapAndCalibrate(page);
    await page.getByLabel('Invert rudder axis').check();
    await page.reload();
    await connectPad(page, WHEEL);
    const panel = page.locator('#controls');
    await expect(panel.getByLabel('Rudder axis', { exact: true })).toHaveText('axis 0');
    await expect(panel.getByLabel('Calibration', { exact: true })).toHaveText(
      'left -0.880, centre 0.060, right 1.000',
    );
    await expect(panel.getByLabel('Midships button')).toHaveText('button 3');
    await expect(panel.getByLabel('Invert rudder axis')).toBeChecked();
    await start(page);
    await setAxis(page, 0, 0, 1); // inverted: full right wheel = full port rudder
    await expectCommand(page, -35);
    await expect(panelCommand(page)).toHaveText('-35.0');
  });
});
