import { expect, test } from '@playwright/test';
import { nextFrames } from './page-helpers';

import {
  expectCommand,
  pageCommandInput,
  panelCommand,
  screenshot,
  ship,
  start,
} from './steering-gamepad-emulation';

test.describe('keyboard steering', () => {
  test('steps, Shift steps, midships, hard over, Space pause, help overlay', async ({ page }) => {
    await page.goto('/');
    await start(page);
    // Focus is on the Start button now: Space must pause, not press Start again.
    await page.keyboard.press('ArrowRight');
    await expectCommand(page, 5);
    await page.keyboard.press('KeyD');
    await expectCommand(page, 10);
    await page.keyboard.press('Shift+ArrowLeft');
    await expectCommand(page, 9);
    await page.keyboard.press('Shift+KeyD');
    await expectCommand(page, 10);
    await page.keyboard.press('KeyA');
    await page.keyboard.press('ArrowLeft');
    await expectCommand(page, 0);
    await page.keyboard.press('ArrowLeft');
    await expectCommand(page, -5);
    await page.keyboard.press('Digit0');
    await expectCommand(page, 0);
    await page.keyboard.press('KeyE');
    await expectCommand(page, 35);
    await expect(page.getByLabel('Active input source')).toHaveText('Keyboard');
    // The ship answers: rudder moves to starboard, the ship turns to starboard.
    await expect.poll(async () => (await ship(page))?.rudderDeg ?? 0).toBeGreaterThan(1);
    await expect.poll(async () => (await ship(page))?.rotDegPerS ?? 0).toBeGreaterThan(0);
    await page.keyboard.press('KeyQ');
    await expectCommand(page, -35);
    await page.keyboard.press('Numpad0');
    await expectCommand(page, 0);

    // Space pauses (simulated time stops) and resumes; the run is not restarted.
    const before = (await ship(page))!.tS;
    await page.keyboard.press('Space');
    await nextFrames(page, 18);
    const paused1 = (await ship(page))!.tS;
    await nextFrames(page, 30);
    const paused2 = (await ship(page))!.tS;
    expect(paused1).toBeGreaterThanOrEqual(before);
    expect(paused2).toBe(paused1);
    await expect(page.getByRole('button', { name: 'Resume', exact: true })).toBeVisible();
    await page.keyboard.press('Space');
    await expect.poll(async () => (await ship(page))!.tS).toBeGreaterThan(paused2);

    // Time acceleration up/down and follow-ship toggle, reflected in the page's toolbar.
    const scale = page.getByLabel('Time acceleration');
    const before2 = await scale.inputValue();
    await page.keyboard.press('BracketRight');
    await expect(scale).not.toHaveValue(before2);
    await page.keyboard.press('BracketLeft');
    await expect(scale).toHaveValue(before2);
    const follow = page.getByLabel('Follow ship');
    const wasFollowing = await follow.isChecked();
    await page.keyboard.press('KeyF');
    await expect(follow).toBeChecked({ checked: !wasFollowing });
    await page.keyboard.press('KeyF');
    await expect(follow).toBeChecked({ checked: wasFollowing });

    // With the map focused the arrows steer (the map's own keyboard panning is off).
    await page.locator('#map').click({ position: { x: 40, y: 300 } });
    await page.keyboard.press('ArrowRight');
    await expectCommand(page, 5);
    await page.keyboard.press('Digit0');
    await expectCommand(page, 0);

    // The help overlay lists the bindings from the table.
    await page.keyboard.press('Shift+Slash');
    const help = page.getByRole('dialog', { name: 'Keyboard controls' });
    await expect(help).toBeVisible();
    await expect(help.getByRole('row', { name: /Hard over to starboard/ })).toContainText('E');
    await expect(help.getByRole('row', { name: /Pause \/ resume/ })).toContainText('Space');
    await expect(help.getByRole('row', { name: /Rudder 1° to port/ })).toContainText('Shift+←');
    await screenshot(page, 'keyboard-help');
    // Steering keys still work with the help open; Escape closes it.
    await page.keyboard.press('ArrowRight');
    await expectCommand(page, 5);
    await page.keyboard.press('Escape');
    await expect(help).toBeHidden();
    await page.keyboard.press('Shift+Slash');
    await expect(help).toBeVisible();
    await page.keyboard.press('Shift+Slash');
    await expect(help).toBeHidden();
  });

  test('a configurable step; the page does not scroll on arrows or Space', async ({ page }) => {
    await page.setViewportSize({ width: 800, height: 400 }); // so the page can scroll
    await page.goto('/');
    await start(page);
    const step = page.getByLabel('Keyboard step (°)');
    await step.fill('2.5');
    await step.press('Enter');
    await page.getByRole('heading', { name: 'Controls', exact: true }).click();
    const y0 = await page.evaluate(() => window.scrollY);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await expectCommand(page, 5);
    await page.keyboard.press('Space');
    await page.keyboard.press('Space');
    expect(await page.evaluate(() => window.scrollY)).toBe(y0);
  });

  test('typing in a form field never steers', async ({ page }) => {
    await page.goto('/');
    await start(page);
    await page.keyboard.press('ArrowRight');
    await expectCommand(page, 5);

    const stepField = page.getByLabel('Keyboard step (°)');
    await stepField.focus();
    for (const k of [
      'ArrowRight',
      'ArrowLeft',
      'KeyD',
      'KeyE',
      'KeyQ',
      'Digit0',
      'Space',
      'BracketRight',
      'KeyF',
    ])
      await page.keyboard.press(k);
    // The page's own rudder command field: arrows move the caret there, not the rudder.
    const t0 = (await ship(page))!.tS;
    const cmd = pageCommandInput(page);
    await cmd.focus();
    for (const k of ['ArrowLeft', 'ArrowRight', 'KeyA', 'KeyD', 'KeyE', 'Space'])
      await page.keyboard.press(k);
    await expect(panelCommand(page)).toHaveText('5.0');
    expect((await ship(page))!.rudderCommandDeg).toBeCloseTo(5, 6);
    // Not paused by the Space typed into fields.
    await expect.poll(async () => (await ship(page))!.tS).toBeGreaterThan(t0);
    await screenshot(page, 'keyboard-typing-in-field');
  });
});
