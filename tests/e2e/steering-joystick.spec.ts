import { expect, test } from '@playwright/test';
import { nextFrames } from './page-helpers';

import {
  G29_ID,
  XBOX_ID,
  connectPad,
  expectCommand,
  installFakeGamepads,
  panelCommand,
  screenshot,
  setAxis,
  setButton,
  ship,
  start,
  tapButton,
} from './steering-gamepad-emulation';

const XBOX = { index: 0, id: XBOX_ID, mapping: 'standard' as const, axes: [0, 0, 0, 0], buttonCount: 17 };

test.describe('standard-mapping joystick', () => {
  test('follow-up: stick position = rudder command; d-pad steps, A midships, Start pauses', async ({
    page,
  }) => {
    await installFakeGamepads(page);
    await page.goto('/');
    await start(page);
    await connectPad(page, XBOX);
    const panel = page.locator('#controls');
    await expect(panel.getByLabel('Connected controllers')).toContainText('Xbox 360 Controller');
    await expect(panel.getByLabel('Connected controllers')).toContainText('standard mapping');
    await expect(panel.getByLabel('Rudder axis', { exact: true })).toHaveText('axis 0');
    await expect(panel.getByLabel('Steering mode')).toHaveValue('followUp');

    // Default dead zone 8 %: 0.5 → (0.5 − 0.08)/0.92 × 35 = 15.98 → 16.0°
    await setAxis(page, 0, 0, 0.5);
    await expectCommand(page, 16);
    await expect(panel.getByLabel('Active input source')).toHaveText('Controller: Xbox 360 Controller');
    await expect(panel.locator('[data-axis="0"]')).toHaveText('0.500');
    await setAxis(page, 0, 0, -1);
    await expectCommand(page, -35);
    await expect.poll(async () => (await ship(page))!.rudderDeg).toBeLessThan(-0.5);
    await screenshot(page, 'joystick-follow-up');

    await tapButton(page, 0, 15); // d-pad right: one step to starboard
    await expectCommand(page, -30);
    await tapButton(page, 0, 0); // A: midships
    await expectCommand(page, 0);
    await nextFrames(page, 12);
    await expectCommand(page, 0); // the stick has not moved: the midships command stays
    await setAxis(page, 0, 0, 0);
    // The command was 0 already: wait until a poll has seen the stick centred, or that poll could
    // land after the key press below and put the command back to 0.
    await expect(panel.locator('[data-axis="0"]')).toHaveText('0.000');
    await expectCommand(page, 0);
    await page.keyboard.press('ArrowRight'); // the keyboard steers alongside
    await expectCommand(page, 5);
    await expect(panel.getByLabel('Active input source')).toHaveText('Keyboard');

    await tapButton(page, 0, 9); // Start: pause
    await expect(page.getByRole('button', { name: 'Resume', exact: true })).toBeVisible();
    await tapButton(page, 0, 9);
    await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
  });

  test('non-follow-up: the stick moves the rudder at the rate; centred it holds', async ({ page }) => {
    await installFakeGamepads(page);
    await page.goto('/');
    await start(page);
    await connectPad(page, XBOX);
    await page.getByLabel('Steering mode').selectOption('nonFollowUp');
    const rate = page.getByLabel('Rate at full deflection (°/s)');
    await expect(rate).toBeEnabled();
    await rate.fill('20');
    await rate.press('Enter');
    await setAxis(page, 0, 0, 1);
    await page.waitForTimeout(500);
    await setAxis(page, 0, 0, 0);
    const held = Number(await panelCommand(page).textContent());
    expect(held).toBeGreaterThan(4); // ~10° after 0.5 s at 20 °/s (frame timing makes it inexact)
    expect(held).toBeLessThan(20);
    await nextFrames(page, 18);
    await expectCommand(page, held);
    await setButton(page, 0, 14, true); // d-pad left held: to port at the rate
    await expect.poll(async () => Number(await panelCommand(page).textContent())).toBeLessThan(held - 2);
    await setButton(page, 0, 14, false);
  });

  test('several controllers: the user picks the one that steers', async ({ page }) => {
    await installFakeGamepads(page);
    await page.goto('/');
    await start(page);
    await connectPad(page, XBOX);
    await connectPad(page, { index: 1, id: G29_ID, mapping: '', axes: [0.06, 1, -1], buttonCount: 25 });
    const list = page.getByLabel('Connected controllers');
    await expect(list.getByRole('listitem')).toHaveCount(2);
    const picker = page.getByLabel('Steering controller');
    await expect(picker).toHaveValue('0'); // the first one connected steers
    await setAxis(page, 0, 0, 1);
    await expectCommand(page, 35);
    await picker.selectOption({ label: 'G29 Driving Force Racing Wheel (#1)' });
    await expect(
      page.locator('#controls').getByRole('heading', { name: /Steering controller: G29/ }),
    ).toBeVisible();
    await setAxis(page, 0, 0, -1); // the Xbox no longer steers
    await nextFrames(page, 18);
    await expectCommand(page, 35);
    await picker.selectOption({ label: 'None (keyboard only)' });
    await expect(
      page.locator('#controls').getByRole('heading', { name: /Steering controller:/ }),
    ).toBeHidden();
    await picker.selectOption({ label: 'Xbox 360 Controller (#0)' });
    await expectCommand(page, -35); // picked again: follow-up takes the stick's position
    await screenshot(page, 'two-controllers');
  });
});
