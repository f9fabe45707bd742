/**
 * `npm run bench:page -- --world-worker`: issue 10.5's measured trial — the same scenario drawn
 * by the same offline map and traffic canvas (bench/page/worker/main.ts), with the World stepped
 * on the main thread (host "main") or in a Web Worker (host "worker"), in the same run, in the
 * same browser, case by case, in ABBA order (main, worker, worker, main for two repetitions) so a
 * load change on the shared machine falls on both.
 *
 * Per run, over the same wall window as the app's cases: bench:page's own figures (rAF p50/p95/max,
 * share > 20 ms, main-thread JS/task/layout ms per frame from CDP, heap, achieved sim s per wall s),
 * and: the age of the state on screen (wall ms from when it was stepped to the end of the frame
 * that shows it; p50/p95) and that as simulated time (age × scale: how far the world is ahead of the
 * picture), the share of frames that drew a new snapshot, the worker's stepping ms per wall s, and
 * a bit-identity check (paused after the window, the worker's transferred snapshot compared byte
 * by byte with a fresh main-thread World stepped as many steps).
 */
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import type { Browser, CDPSession, Page } from '@playwright/test';
import config from '../../../playwright.config';
import type { CaseFigures } from '../report';
import type { FrameFigures } from '../run';
import { benchScenario } from '../scenario';
import { percentile } from '../stats';
import type { BenchWorldPage, Shown, WorldHost } from './main';

/** The cases of issue 10.5's brief: ships × time scale. */
export const WORLD_HOST_CASES: readonly (readonly [number, number])[] = [
  [10, 10],
  [1000, 10],
  [5000, 1],
  [5000, 10],
];

export interface WorldHostDeps {
  readonly browser: Browser;
  readonly port: number;
  readonly wallS: number;
  readonly frameFigures: (
    intervals: number[],
    m0: Record<string, number>,
    m1: Record<string, number>,
  ) => FrameFigures;
  readonly metrics: (cdp: CDPSession) => Promise<Record<string, number>>;
  readonly log: (s: string) => void;
}

export interface WorldHostCase extends CaseFigures {
  host: WorldHost;
  rep: number;
  /** Wall ms from stepping the shown state to the end of its frame: p50, p95. */
  snapshotAgeP50Ms: number;
  snapshotAgeP95Ms: number;
  /** Simulated s the world is ahead of the picture (age × scale), p95. */
  simLagP95S: number;
  /** Frames that drew a new snapshot. */
  freshShare: number;
  /**
   * Main-thread JS ms per wall s (JS/frame × frames ÷ wall s): JS/frame alone grows with the frame
   * interval when a slow frame has more steps to run, per second it does not.
   */
  scriptMsPerWallS: number;
  /** Worker thread ms spent stepping per wall s (NaN for host main: it is in JS/frame). */
  workerStepMsPerWallS: number;
  /** Paused after the window: steps compared and bytes that differ from a main-thread World's. */
  verifiedSteps: number;
  differingBytes: number;
}

export interface WorldHostResult {
  /** The bench page with no world, per host: the reference of the ratios is host main's. */
  idle: Record<WorldHost, FrameFigures>;
  cases: WorldHostCase[];
}

/** Builds the bench page into `appDist`/world-worker/ (served beside the app). */
export function buildWorldHostPage(root: string, appDist: string): void {
  execFileSync(
    'npx',
    [
      'vite',
      'build',
      '--config',
      join(root, 'bench/page/worker/vite.config.ts'),
      '--outDir',
      join(appDist, 'world-worker'),
      '--emptyOutDir',
      '--logLevel',
      'warn',
    ],
    { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] },
  );
}

async function openHost(
  d: WorldHostDeps,
  host: WorldHost,
): Promise<{ page: Page; cdp: CDPSession; close(): Promise<void> }> {
  const context = await d.browser.newContext({
    viewport: config.use?.viewport ?? { width: 1280, height: 720 },
  });
  const page = await context.newPage();
  await page.addInitScript({ content: 'window.__name = (f) => f;' });
  page.on('pageerror', (e) => d.log(`  page error (${host}): ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') d.log(`  console (${host}): ${m.text()}`);
  });
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.goto(`http://127.0.0.1:${d.port}/world-worker/?host=${host}`);
  await page
    .waitForFunction(() => document.getElementById('map')?.dataset.mtsLand === '10m', undefined, {
      timeout: 20_000,
    })
    .catch(() => d.log('  (the 10m land was not drawn in time; measuring anyway)'));
  await page.waitForTimeout(500);
  return { page, cdp, close: () => context.close() };
}

interface Window {
  intervals: number[];
  ages: number[];
  fresh: number;
  startTS: number;
  endTS: number;
  wallS: number;
}

/** rAF intervals over `ms`, with what each frame showed (registered after the page's own loop). */
function collect(ms: number): Promise<Window> {
  return new Promise((done) => {
    const ww = (window as unknown as { __ww: BenchWorldPage }).__ww;
    const intervals: number[] = [];
    const ages: number[] = [];
    let fresh = 0;
    // From the first frame's picture to the last one's: both ends are drawn states (a long frame
    // does not count wall time before the window as simulated time in it).
    let startTS = 0;
    let start = -1;
    let last = -1;
    const frame = (now: number) => {
      const s: Shown | null = ww.shown();
      if (last >= 0) {
        intervals.push(now - last);
        ages.push(s?.ageMs ?? NaN);
        if (s?.fresh) fresh++;
      } else {
        startTS = s?.tS ?? 0;
        start = now;
      }
      last = now;
      if (now - start < ms) requestAnimationFrame(frame);
      else done({ intervals, ages, fresh, startTS, endTS: s?.tS ?? 0, wallS: (now - start) / 1000 });
    };
    requestAnimationFrame(frame);
  });
}

async function measureIdle(d: WorldHostDeps, host: WorldHost): Promise<FrameFigures> {
  const { page, cdp, close } = await openHost(d, host);
  try {
    const m0 = await d.metrics(cdp);
    const w = await page.evaluate(collect, d.wallS * 1000);
    return d.frameFigures(w.intervals, m0, await d.metrics(cdp));
  } finally {
    await close();
  }
}

async function measureRun(
  d: WorldHostDeps,
  host: WorldHost,
  n: number,
  scale: number,
  rep: number,
  idle: FrameFigures,
): Promise<WorldHostCase> {
  const { page, cdp, close } = await openHost(d, host);
  const json = JSON.stringify(benchScenario(n));
  try {
    await page.evaluate(([j, s]) => (window as unknown as { __ww: BenchWorldPage }).__ww.load(j, s), [
      json,
      scale,
    ] as const);
    await page.waitForTimeout(1000);
    const stats = () =>
      page.evaluate(() => (window as unknown as { __ww: BenchWorldPage }).__ww.workerStats());
    const m0 = await d.metrics(cdp);
    const s0 = await stats();
    const w = await page.evaluate(collect, d.wallS * 1000);
    const m1 = await d.metrics(cdp);
    const s1 = await stats();
    const f = d.frameFigures(w.intervals, m0, m1);
    const v = await page.evaluate(() => (window as unknown as { __ww: BenchWorldPage }).__ww.verify());
    const ages = w.ages.filter(Number.isFinite);
    return {
      build: `ww-${host}`,
      ships: n,
      scale,
      ...f,
      p50Ratio: f.p50Ms / idle.p50Ms,
      p95Ratio: f.p95Ms / idle.p95Ms,
      achievedScale: (w.endTS - w.startTS) / w.wallS,
      encounters: { checks: 0, skipped: 0, lastCheckMs: NaN },
      host,
      rep,
      scriptMsPerWallS: (f.scriptMsPerFrame * f.frames) / w.wallS,
      snapshotAgeP50Ms: percentile(ages, 50),
      snapshotAgeP95Ms: percentile(ages, 95),
      simLagP95S: (percentile(ages, 95) / 1000) * scale,
      freshShare: w.fresh / Math.max(1, w.intervals.length),
      workerStepMsPerWallS: s0 && s1 ? (s1.stepMs - s0.stepMs) / w.wallS : NaN,
      verifiedSteps: v.steps,
      differingBytes: v.differingBytes,
    };
  } catch (e) {
    const error = (e as Error).message.split('\n')[0];
    d.log(`  could not run: ${error}`);
    return {
      build: `ww-${host}`,
      ships: n,
      scale,
      ...d.frameFigures([], {}, {}),
      p50Ratio: NaN,
      p95Ratio: NaN,
      achievedScale: NaN,
      error,
      host,
      rep,
      scriptMsPerWallS: NaN,
      snapshotAgeP50Ms: NaN,
      snapshotAgeP95Ms: NaN,
      simLagP95S: NaN,
      freshShare: NaN,
      workerStepMsPerWallS: NaN,
      verifiedSteps: 0,
      differingBytes: NaN,
    };
  } finally {
    await close();
  }
}

export async function worldHostBench(
  d: WorldHostDeps,
  cases: readonly (readonly [number, number])[] = WORLD_HOST_CASES,
  reps = 2,
): Promise<WorldHostResult> {
  d.log('world host: idle bench page (main, worker) …');
  const idle = { main: await measureIdle(d, 'main'), worker: await measureIdle(d, 'worker') };
  const out: WorldHostCase[] = [];
  for (const [n, scale] of cases)
    for (let rep = 0; rep < reps; rep++) {
      const order: WorldHost[] = rep % 2 === 0 ? ['main', 'worker'] : ['worker', 'main'];
      for (const host of order) {
        d.log(`world host ${host}: ${n} ship(s) ×${scale} (rep ${rep + 1}/${reps}) …`);
        out.push(await measureRun(d, host, n, scale, rep, idle.main));
      }
    }
  return { idle, cases: out };
}

const f1 = (x: number) => (Number.isFinite(x) ? x.toFixed(1) : '—');
const f2 = (x: number) => (Number.isFinite(x) ? x.toFixed(2) : '—');

function table(head: string[], rows: string[][]): string {
  const w = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (r: string[]) => r.map((c, i) => (i < 2 ? c.padEnd(w[i]) : c.padStart(w[i]))).join('  ');
  return [line(head), w.map((x) => '-'.repeat(x)).join('  '), ...rows.map(line)].join('\n');
}

/** Median over the repetitions (robust to the one run a neighbour's build lands on). */
function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const h = s.length >> 1;
  return s.length === 0 ? Number.NaN : s.length % 2 ? s[h] : (s[h - 1] + s[h]) / 2;
}

/** The new figures per run, then per case worker ÷ main (medians over the repetitions). */
export function formatWorldHost(r: WorldHostResult): string {
  const idle = (h: WorldHost) =>
    `${f1(r.idle[h].p50Ms)}/${f1(r.idle[h].p95Ms)} ms, JS ${f2(r.idle[h].scriptMsPerFrame)}`;
  const rows = r.cases.map((c) => [
    c.build,
    `${c.ships} × ${c.scale}`,
    String(c.rep + 1),
    `${f1(c.snapshotAgeP50Ms)}/${f1(c.snapshotAgeP95Ms)}`,
    f2(c.simLagP95S),
    `${(100 * c.freshShare).toFixed(0)}%`,
    f1(c.scriptMsPerWallS),
    f1(c.workerStepMsPerWallS),
    c.error
      ? 'could not run'
      : c.differingBytes === 0
        ? `yes (${c.verifiedSteps} steps)`
        : `NO: ${c.differingBytes} bytes`,
  ]);
  const ratios: string[][] = [];
  const keys = [...new Set(r.cases.map((c) => `${c.ships}×${c.scale}`))];
  for (const k of keys) {
    const of = (h: WorldHost) =>
      r.cases.filter((c) => `${c.ships}×${c.scale}` === k && c.host === h && !c.error);
    const m = of('main');
    const w = of('worker');
    const q = (
      key: 'p50Ms' | 'p95Ms' | 'missedShare' | 'scriptMsPerFrame' | 'taskMsPerFrame' | 'achievedScale',
    ) => f2(median(w.map((c) => c[key])) / median(m.map((c) => c[key])));
    ratios.push([
      k,
      `${f1(median(m.map((c) => c.p50Ms)))}/${f1(median(m.map((c) => c.p95Ms)))}`,
      `${f1(median(w.map((c) => c.p50Ms)))}/${f1(median(w.map((c) => c.p95Ms)))}`,
      q('p50Ms'),
      q('p95Ms'),
      `${(100 * median(m.map((c) => c.missedShare))).toFixed(0)}% → ${(100 * median(w.map((c) => c.missedShare))).toFixed(0)}%`,
      `${f2(median(m.map((c) => c.scriptMsPerFrame)))} → ${f2(median(w.map((c) => c.scriptMsPerFrame)))}`,
      `${f1(median(m.map((c) => c.scriptMsPerWallS)))} → ${f1(median(w.map((c) => c.scriptMsPerWallS)))} + ${f1(median(w.map((c) => c.workerStepMsPerWallS)))}`,
      q('taskMsPerFrame'),
      `${f1(median(m.map((c) => c.achievedScale)))} → ${f1(median(w.map((c) => c.achievedScale)))}`,
    ]);
  }
  return (
    `World host trial (issue 10.5): bench-only page, same map and traffic canvas, world on the main thread or in a Worker\n` +
    `idle bench page: main ${idle('main')}; worker ${idle('worker')} (ratios above are to host main's idle)\n` +
    table(
      [
        'build',
        'ships × scale',
        'rep',
        'shown age p50/p95 ms',
        'sim lag p95 s',
        'fresh frames',
        'main JS ms/s',
        'worker step ms/s',
        'bit-identical',
      ],
      rows,
    ) +
    '\n\nWorker ÷ main per case (medians over the repetitions)\n' +
    table(
      [
        'ships × scale',
        'main p50/p95',
        'worker p50/p95',
        'p50 ratio',
        'p95 ratio',
        '>20ms',
        'JS/frame ms',
        'main JS ms/s → + worker step ms/s',
        'task/frame ratio',
        'sim s/wall s',
      ],
      ratios,
    )
  );
}
