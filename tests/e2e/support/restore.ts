/** Reloading the page and reading how it restored the run (window.__mts.restoreInfo()). */
import { expect, type Page } from '@playwright/test';
import type { RestoreInfo } from '../../../src/app/persist/runRestore';

/** Reloads the page and waits until it says it restored the run; returns how it did. */
export async function reloadAndRestore(page: Page): Promise<RestoreInfo> {
  await page.reload();
  await expect(page.getByRole('status').filter({ hasText: 'Restored your run' })).toBeVisible({
    timeout: 120_000,
  });
  return (await page.evaluate(() => window.__mts.restoreInfo())) as RestoreInfo;
}
