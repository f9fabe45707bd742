/**
 * The "background or stalled" notice, said once per stall (issue 13.8). A background window's
 * frames are throttled by the browser to about one a second; here the page's requestAnimationFrame
 * is throttled the same way (each frame waits 1.2 s in a timer before the browser's own frame, so
 * the loop gets real frame times 1.2 s apart) — the loop drops a little time on every such frame.
 * Before the fix the notice was said on every one of them.
 */
import { expect, test } from '@playwright/test';
import { openApp, waitForSimTime } from './page-helpers';
import { TIMED } from './support/timed';

declare global {
  interface Window {
    __rafThrottleMs: number;
    __throttledFrames: number;
    __stallNotices: number;
  }
}

test(
  'a throttled (background) window: the stalled notice is said once per stall, not every second',
  TIMED,
  async ({ page }) => {
    test.setTimeout(90_000);
    await page.addInitScript(() => {
      window.__rafThrottleMs = 0;
      window.__throttledFrames = 0;
      const raf = window.requestAnimationFrame.bind(window);
      window.requestAnimationFrame = (cb: FrameRequestCallback): number => {
        if (window.__rafThrottleMs <= 0) return raf(cb);
        window.setTimeout(
          () =>
            raf((t) => {
              window.__throttledFrames++;
              cb(t);
            }),
          window.__rafThrottleMs,
        );
        return 0;
      };
    });
    await openApp(page);
    // Count every time the notice is (re)written with the stalled message.
    await page.evaluate(() => {
      window.__stallNotices = 0;
      const el = document.getElementById('notice')!;
      new MutationObserver(() => {
        if (/background or stalled/.test(el.textContent ?? '')) window.__stallNotices++;
      }).observe(el, { childList: true, characterData: true, subtree: true });
    });
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');
    await waitForSimTime(page, 3);
    const before = await page.evaluate(() => window.__stallNotices);

    // Throttle: frames 1.2 s apart, each dropping 0.2 s × 10 of simulated time.
    await page.evaluate(() => (window.__rafThrottleMs = 1200));
    const t0 = await page.evaluate(() => window.__mts.snapshot()!.tS);
    await page.waitForFunction((n) => window.__stallNotices > n, before, { timeout: 20_000 });
    await expect(page.locator('#notice')).toContainText('The page was in the background or stalled');
    // Each throttled frame of the loop runs 1 s of wall time × 10: 80 s simulated are ≥ 8 frames.
    const t1 = (await waitForSimTime(page, t0 + 80, 40_000)).tS;
    expect(await page.evaluate(() => window.__throttledFrames)).toBeGreaterThanOrEqual(8);
    expect((await page.evaluate(() => window.__stallNotices)) - before).toBe(1);

    // In front again for longer than the quiet time, then a second stall: said once more.
    await page.evaluate(() => (window.__rafThrottleMs = 0));
    const t2 = (await waitForSimTime(page, t1 + 50)).tS; // ≥ 5 s of frames on time at ×10
    expect(t2).toBeGreaterThan(t1);
    await page.evaluate(() => {
      window.__throttledFrames = 0;
      window.__rafThrottleMs = 1200;
    });
    await waitForSimTime(page, t2 + 50, 40_000);
    expect((await page.evaluate(() => window.__stallNotices)) - before).toBe(2);
    await page.evaluate(() => (window.__rafThrottleMs = 0));
  },
);
