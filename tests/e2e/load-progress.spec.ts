/**
 * A big file's progress line ends with its reading, and a refusal stays until dismissed: after a
 * refused 12 000-ship file or a 10⁶-deep nesting, no "Reading …" line is left behind (it looked
 * like a hang), and the refusal does not vanish on a timer.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { openApp } from './page-helpers';

const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

async function pick(page: Page, name: string, text: string): Promise<void> {
  await page.locator('input[type=file]').setInputFiles({
    name,
    mimeType: 'application/json',
    buffer: Buffer.from(text),
  });
}

const files: [string, () => string, RegExp][] = [
  [
    'many.json',
    () =>
      JSON.stringify({
        ...example,
        ships: Array.from({ length: 12_000 }, (_, i) => ({ ...example.ships[0], name: `S${i}` })),
      }),
    /many\.json was not loaded — .*ships.*Nothing was changed\./,
  ],
  [
    'deep.json',
    () => '['.repeat(1_000_000) + ']'.repeat(1_000_000),
    /deep\.json was not loaded — .*Nothing was changed\./,
  ],
];

for (const [name, text, refused] of files)
  test(`${name}: refused, the refusal stays until dismissed and no progress line is left`, async ({
    page,
  }) => {
    test.setTimeout(90_000);
    await openApp(page);
    const notice = page.locator('#notice');
    const banner = page.locator('#error-banner');
    const body = text();
    expect(body.length).toBeGreaterThan(1024 * 1024); // big enough for its progress to show
    // every text the notice shows, to know the progress line was there
    await page.evaluate(() => {
      const el = document.getElementById('notice')!;
      const seen: string[] = [];
      (window as unknown as { __noticeTexts: string[] }).__noticeTexts = seen;
      new MutationObserver(() => seen.push(el.textContent ?? '')).observe(el, {
        childList: true,
        characterData: true,
        subtree: true,
      });
    });
    await pick(page, name, body);
    await expect(banner).toHaveText(refused, { timeout: 30_000 });
    await expect(notice).not.toContainText('Reading');
    const seen = await page.evaluate(() => (window as unknown as { __noticeTexts: string[] }).__noticeTexts);
    expect(seen.some((t) => t.startsWith(`Reading ${name}:`))).toBe(true);
    // longer than any notice's timer (INFO_MS, 8 s, in src/page/notices.ts): the refusal is still
    // there, and no progress line came back
    await page.waitForTimeout(9_000);
    await expect(banner).toHaveText(refused);
    await expect(notice).not.toContainText('Reading');
    await banner.getByRole('button', { name: 'Dismiss' }).click();
    await expect(banner).toBeEmpty();
  });
