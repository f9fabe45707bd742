/**
 * Emulated controllers for the steering specs (ENVIRONMENT.md): navigator.getGamepads is
 * overridden in an init script, and connect/disconnect dispatch a plain Event with a `gamepad`
 * property (new GamepadEvent(...) refuses a fake pad). Pads are plain objects the test mutates.
 */
import { expect, type Locator, type Page } from '@playwright/test';
import { nextFrames } from './page-helpers';

export interface FakePadSpec {
  readonly index: number;
  readonly id: string;
  readonly mapping: '' | 'standard';
  readonly axes: readonly number[];
  readonly buttonCount: number;
}

interface FakePad {
  id: string;
  index: number;
  connected: boolean;
  mapping: string;
  timestamp: number;
  axes: number[];
  buttons: { pressed: boolean; touched: boolean; value: number }[];
}

declare global {
  interface Window {
    __fakePads: (FakePad | null)[];
  }
}

export const G29_ID = 'G29 Driving Force Racing Wheel (Vendor: 046d Product: c24f)';
export const XBOX_ID = 'Xbox 360 Controller (XInput STANDARD GAMEPAD)';

/** Call before page.goto: getGamepads returns the fake slots. */
export async function installFakeGamepads(page: Page): Promise<void> {
  await page.addInitScript(() => {
    window.__fakePads = [null, null, null, null];
    Object.defineProperty(Navigator.prototype, 'getGamepads', {
      configurable: true,
      value: () => window.__fakePads.slice(),
    });
  });
}

export async function connectPad(page: Page, spec: FakePadSpec): Promise<void> {
  await page.evaluate((s) => {
    const pad = {
      id: s.id,
      index: s.index,
      connected: true,
      mapping: s.mapping,
      timestamp: performance.now(),
      axes: s.axes.slice(),
      buttons: Array.from({ length: s.buttonCount }, () => ({ pressed: false, touched: false, value: 0 })),
    };
    window.__fakePads[s.index] = pad;
    const e = new Event('gamepadconnected');
    Object.defineProperty(e, 'gamepad', { value: pad });
    window.dispatchEvent(e);
  }, spec);
}

export async function unplugPad(page: Page, index: number): Promise<void> {
  await page.evaluate((i) => {
    const pad = window.__fakePads[i];
    if (!pad) return;
    pad.connected = false;
    window.__fakePads[i] = null;
    const e = new Event('gamepaddisconnected');
    Object.defineProperty(e, 'gamepad', { value: pad });
    window.dispatchEvent(e);
  }, index);
}

export async function setAxis(page: Page, index: number, axis: number, value: number): Promise<void> {
  await page.evaluate(
    ([i, a, v]) => {
      const pad = window.__fakePads[i];
      if (!pad) throw new Error(`no pad ${i}`);
      pad.axes[a] = v;
      pad.timestamp = performance.now();
    },
    [index, axis, value] as const,
  );
}

export async function setButton(page: Page, index: number, button: number, pressed: boolean): Promise<void> {
  await page.evaluate(
    ([i, b, p]) => {
      const pad = window.__fakePads[i];
      if (!pad) throw new Error(`no pad ${i}`);
      pad.buttons[b] = { pressed: p, touched: p, value: p ? 1 : 0 };
      pad.timestamp = performance.now();
    },
    [index, button, pressed] as const,
  );
}

/** Press and release, leaving a few frames in between so the per-frame poll sees both. */
export async function tapButton(page: Page, index: number, button: number): Promise<void> {
  await setButton(page, index, button, true);
  await nextFrames(page, 3);
  await setButton(page, index, button, false);
  await nextFrames(page, 3);
}

// ---------- reading the page ----------

export interface ShipView {
  tS: number;
  headingDeg: number;
  rotDegPerS: number;
  rudderDeg: number;
  rudderCommandDeg: number;
}

export async function ship(page: Page): Promise<ShipView | null> {
  return page.evaluate(() => {
    const w = window as unknown as { __mts?: { snapshot(): { ships: ShipView[] } | null } };
    const s = w.__mts?.snapshot();
    if (!s || s.ships.length === 0) return null;
    const { tS, headingDeg, rotDegPerS, rudderDeg, rudderCommandDeg } = s.ships[0];
    return { tS, headingDeg, rotDegPerS, rudderDeg, rudderCommandDeg };
  });
}

export function panelCommand(page: Page): Locator {
  return page.getByLabel('Resulting rudder command (°)', { exact: true });
}

/** The page's own "Rudder command (°)" input (it follows the current command). */
export function pageCommandInput(page: Page): Locator {
  return page.getByLabel('Rudder command (°)', { exact: true });
}

export function currentValue(page: Page, label: string): Locator {
  return page.getByRole('region', { name: 'Current values' }).getByLabel(label, { exact: true });
}

export async function expectCommand(page: Page, deg: number): Promise<void> {
  await expect(panelCommand(page)).toHaveText(deg.toFixed(1));
  await expect.poll(async () => (await ship(page))?.rudderCommandDeg).toBeCloseTo(deg, 1);
  await expect.poll(async () => Number(await pageCommandInput(page).inputValue())).toBeCloseTo(deg, 1);
}

/** Starts the run with the page's defaults; the test's steering starts from midships (key 0). */
export async function start(page: Page, midships = true): Promise<void> {
  await page.getByRole('button', { name: 'Start', exact: true }).click();
  await expect.poll(async () => (await ship(page))?.tS ?? -1).toBeGreaterThan(0);
  if (midships) {
    await page.keyboard.press('Digit0');
    await expect(panelCommand(page)).toHaveText('0.0');
  }
}

/** The whole page, and the Controls panel on its own (it sits in a scrolling side column). */
export async function screenshot(page: Page, name: string): Promise<void> {
  await page.screenshot({ path: `test-results/screens/${name}.png` });
  const size = page.viewportSize();
  await page.setViewportSize({ width: 1280, height: 1800 }); // room for the whole side column
  await page.locator('#controls').screenshot({ path: `test-results/screens/${name}-panel.png` });
  if (size) await page.setViewportSize(size);
}
