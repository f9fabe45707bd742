/** Scenario files in e2e tests: loaded into the page as a user picks one, written for the CLI. */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';

/** Picks `scenario` (as JSON, named `name`) in the page's Load scenario file input. */
export async function loadScenario(page: Page, scenario: object, name: string): Promise<void> {
  await page.locator('input[type=file]').setInputFiles({
    name,
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(scenario)),
  });
}

/** Writes `scenario` as s.json in a fresh temporary folder (prefix `prefix`); returns both paths. */
export function writeScenario(scenario: object, prefix: string): { dir: string; file: string } {
  const dir = mkdtempSync(join(tmpdir(), prefix));
  const file = join(dir, 's.json');
  writeFileSync(file, JSON.stringify(scenario));
  return { dir, file };
}
