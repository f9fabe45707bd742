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
  // bridge's ports and scenario files are per test), so the suite runs on two workers. The tests
  // tagged @timed hold a wall-clock bound (a restore in under 2 s, a jump in under 1 s, a throttled
  // frame's notice): npm test runs their project after the other one, on one worker, with nothing
  // beside it. (Not as a project dependency: a dependency runs in full whatever the filter, so one
  // spec file asked for would run the whole suite.)
  workers: Number(process.env.MTS_E2E_WORKERS ?? 2),
  fullyParallel: true,
  projects: [
    { name: 'e2e', grepInvert: /@timed/ },
    { name: 'timed', grep: /@timed/, workers: 1 },
  ],
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: [['list'], ['json', { outputFile: process.env.MTS_E2E_JSON ?? 'test-results/playwright.json' }]],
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
    // MTS_E2E_BUILT: the app in outDir is this checkout's, built by the run before (npm test's second project).
    command: `${process.env.MTS_E2E_BUILT ? '' : `npx vite build --outDir ${outDir} && `}npx vite preview --outDir ${outDir} --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${port}`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
