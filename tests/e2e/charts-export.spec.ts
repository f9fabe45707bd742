/**
 * Graphs as PNG and CSV (issue 12.4): the heading and rate-of-turn charts' buttons give a PNG that
 * decodes (signature, CRCs, pixels; and the browser's own decoder) showing the lines, and a CSV
 * whose columns are named and whose last row is the ship's state when paused.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { fill, openApp, snapshot, waitForSimTime } from './page-helpers';
import { readPng } from './support/png';

async function save(page: Page, name: string, path: string): Promise<Buffer> {
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name }).click();
  const d = await download;
  await d.saveAs(path);
  return readFileSync(path);
}

test('heading and rate-of-turn charts saved as PNG and CSV', async ({ page }, testInfo) => {
  await openApp(page);
  await fill(page, 'Rudder command (°)', 20);
  await page.getByRole('button', { name: 'Start' }).click();
  await page.getByLabel('Time acceleration').selectOption('10');
  await waitForSimTime(page, 40);
  // A sample per frame: a loaded machine draws fewer frames in those 4 s, so wait for the samples.
  await expect
    .poll(() => page.evaluate(() => window.__mts.chartPoints('heading', 0)), { timeout: 30_000 })
    .toBeGreaterThan(50);
  await page.getByRole('button', { name: 'Pause' }).click();
  const s = await snapshot(page);
  const own = s.ships[0];

  // PNG: decodes, the chart's canvas size plus the title band, white ground, the line drawn.
  const canvasPx = await page
    .getByRole('img', { name: 'Heading vs Time chart' })
    .evaluate((c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height]);
  const pngBytes = await save(page, 'Save Heading vs Time as PNG', testInfo.outputPath('heading.png'));
  const png = readPng(pngBytes);
  expect(png.width).toBe(canvasPx[0]);
  expect(png.height).toBeGreaterThan(canvasPx[1]);
  const at = (x: number, y: number) =>
    Array.from(
      png.pixels.subarray((y * png.width + x) * png.channels, (y * png.width + x) * png.channels + 3),
    );
  expect(at(0, 0)).toEqual([255, 255, 255]);
  let coloured = 0; // the own ship's line: saturated, not grey
  for (let i = 0; i < png.width * png.height; i++) {
    const [r, g, b] = png.pixels.subarray(i * png.channels, i * png.channels + 3);
    if (Math.max(r, g, b) - Math.min(r, g, b) > 80) coloured++;
  }
  expect(coloured).toBeGreaterThan(200);
  // The browser's own decoder agrees on the size.
  const decoded = await page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    return [bmp.width, bmp.height];
  }, pngBytes.toString('base64'));
  expect(decoded).toEqual([png.width, png.height]);
  readPng(await save(page, 'Save Rate of Turn vs Time as PNG', testInfo.outputPath('rot.png')));

  // CSV: named columns; one row per sample; the last row is the paused ship.
  const heading = (await save(page, 'Save Heading vs Time as CSV', testInfo.outputPath('heading.csv')))
    .toString()
    .trim()
    .split('\n');
  expect(heading[0]).toBe('t_s,ship_index,ship,heading_deg');
  expect(heading.length).toBeGreaterThan(50);
  const last = heading.at(-1)!.split(',');
  expect(Number(last[0])).toBeCloseTo(s.tS, 3);
  expect(last[1]).toBe('0');
  expect(Number(last[3])).toBeCloseTo(own.headingDeg, 5);
  const times = heading.slice(1).map((l) => Number(l.split(',')[0]));
  expect(times.every((t, i) => i === 0 || t > times[i - 1])).toBe(true);

  const rot = (await save(page, 'Save Rate of Turn vs Time as CSV', testInfo.outputPath('rot.csv')))
    .toString()
    .trim()
    .split('\n');
  expect(rot[0]).toBe('t_s,ship_index,ship,rot_deg_per_s,rudder_deg');
  const lastRot = rot.at(-1)!.split(',');
  expect(Number(lastRot[3])).toBeCloseTo(own.rotDegPerS, 5);
  expect(Number(lastRot[4])).toBe(20);

  // Full run: bucket rows with min and max.
  await page.getByLabel('Full run').check();
  const full = (await save(page, 'Save Heading vs Time as CSV', testInfo.outputPath('heading-full.csv')))
    .toString()
    .trim()
    .split('\n');
  expect(full[0]).toBe(
    't_start_s,t_end_s,ship_index,ship,heading_unwrapped_min_deg,heading_unwrapped_max_deg',
  );
  expect(Number(full[1].split(',')[0])).toBeLessThan(1);
  expect(Number(full.at(-1)!.split(',')[1])).toBeCloseTo(s.tS, 3);
  await page.screenshot({ path: 'test-results/charts-export.png' });
});
