import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';

// Debian's Chromium where it exists (these machines cannot download Playwright's browsers);
// Playwright's own browser elsewhere; CHROMIUM_PATH overrides both.
const debianChromium = '/usr/bin/chromium';
// MTS_E2E_PORT lets several checkouts/developers run the suite at once without sharing a server.
const port = Number(process.env.MTS_E2E_PORT ?? 4173);
// Its own build folder per port, so a concurrent build elsewhere cannot swap files under a run.
const outDir = port === 4173 ? 'dist' : `dist-e2e-${port}`;
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync(debianChromium) ? debianChromium : undefined);

export default defineConfig({
  testDir: 'tests/e2e',
  outputDir: 'test-results/e2e-artifacts',
  // Every test stands on its own (its own browser context, its own localStorage and IndexedDB; the
  // bridge's ports and scenario files are per test), so MTS_E2E_WORKERS=2 runs the suite on two
  // workers (9.2–9.7 min here against about 14 on one). One worker by default: beside a second
  // worker the timed tests (the 5 000-ship restore in under 2 s) missed their bound once in two
  // clean runs; they are to run on their own before two workers become the default.
  workers: Number(process.env.MTS_E2E_WORKERS ?? 1),
  fullyParallel: true,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: [['list'], ['json', { outputFile: 'test-results/playwright.json' }]],
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    viewport: { width: 1280, height: 720 },
    launchOptions: {
      executablePath,
      args: [
        '--headless',
        '--no-sandbox',
        '--disable-gpu',
        '--disable-quic',
        '--no-first-run',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
      ],
    },
  },
  webServer: {
    // --bypass-lock: vite 8 refuses to preview while another vite process of this project runs (e.g. `npm start`).
    command: `npx vite build --outDir ${outDir} && npx vite preview --outDir ${outDir} --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${port}`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
