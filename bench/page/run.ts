/**
 * `npm run bench:page` — the page's frame budget in headless Chromium (figures, not pass/fail).
 *
 * Builds the app (vite build → dist-bench-page/), serves it on 127.0.0.1:4299 (--port N: N, and the
 * --before build on N − 1), launches the same
 * Chromium with the same args as playwright.config.ts, and measures:
 *  - cold load: time until the map (land) is first drawn, first interactive time (no long task for
 *    5 s after it, as Lighthouse's TTI), and the start-up long tasks (count, total, longest);
 *  - an idle page (the app loaded, nothing running): rAF intervals — the reference of every ratio;
 *  - early Start: Start pressed as soon as the page answers, ×10: stalled notices and lost time;
 *  - per case (ships × time scale): a generated scenario file (bench/page/scenario.ts) loaded
 *    through the page's "Load scenario" input, the view set on the fleet (zoom 11), Start, the
 *    scale chosen, 1 s warm-up, then WALL seconds of rAF intervals: p50 / p95 / max, the share of
 *    frames over 20 ms (a missed vsync: > 16.7 ms with jitter margin), main-thread time per frame
 *    from CDP Performance.getMetrics deltas (ScriptDuration = JS; TaskDuration = all main-thread
 *    tasks, incl. style, layout and paint; Layout+RecalcStyle separately) divided by frames,
 *    JSHeapUsedSize at the end of the window, and the achieved time scale (simulated s per wall s).
 *
 * Options: --json (JSON on stdout), --port N (see above), --before-only (measure only the --before folder), --ships 1,10 --scales 10 (subset), --wall S (default 4),
 * --before DIR (also measure a prebuilt app folder, e.g. main built into dist-before/, side by
 * side in the same run, case by case), --no-build, --profile (CPU profile and allocation sampling
 * per case: top functions printed, .cpuprofile files under bench-results/page/),
 * --long [HOURS] (instead of the cases: one run of --long-ships (default 10) ships at ×100 for HOURS
 * simulated hours (default 6; 36 s wall per hour), with frame time and heap per simulated hour;
 * --heap-snapshots adds heap snapshots at hour 0, hour 1 and the end, written under
 * bench-results/page/ and compared by owner; --long-ships N for the fleet size).
 * --world-worker (issue 10.5: after the cases, the world-host trial of bench/page/worker/cases.ts —
 * a bench-only page with the World on the main thread or in a Worker; --ww-cases 1000x10,5000x1
 * (default the brief's four), --ww-reps N (default 2, ABBA order), --ww-only (no app cases)).
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { chromium, type Browser, type CDPSession, type Page } from '@playwright/test';
import config from '../../playwright.config';
import { benchScenario, BENCH_CENTER } from './scenario';
import { serveDir } from './server';
import { firstInteractiveMs, percentile, type LongTask } from './stats';
import { formatHeapDiff, takeHeapSnapshot, type HeapSummary } from './heapSnapshot';
import {
  formatCases,
  formatLong,
  formatStartup,
  HOUR0_S,
  type CaseFigures,
  type BuildStartup,
  type LongFigures,
} from './report';
import { buildWorldHostPage, formatWorldHost, worldHostBench, WORLD_HOST_CASES } from './worker/cases';

const argv = process.argv.slice(2);
const flag = (name: string) => argv.includes(name);
const opt = (name: string): string | undefined => {
  const i = argv.indexOf(name);
  return i >= 0 && argv[i + 1] && !argv[i + 1].startsWith('--') ? argv[i + 1] : undefined;
};
const list = (name: string, dflt: number[]) => (opt(name) ? opt(name)!.split(',').map(Number) : dflt);

const WORLD_WORKER = flag('--world-worker');
const SHIPS = flag('--ww-only') ? [] : list('--ships', [1, 10, 100, 1000, 5000]);
const SCALES = list('--scales', [1, 10, 100]);
const WALL_S = Number(opt('--wall') ?? 4);
const JSON_OUT = flag('--json');
const PROFILE = flag('--profile');
const LONG = flag('--long');
const LONG_HOURS = Number(opt('--long') ?? 6);
const LONG_SHIPS = Number(opt('--long-ships') ?? 10);
/** --long: heap snapshots at hour 0, hour 1 and the end, compared by owner (heapSnapshot.ts). */
const HEAP_SNAPSHOTS = flag('--heap-snapshots');
/** The measured build's port; a --before build is served on the port below it. */
const PORT = Number(opt('--port') ?? 4299);
const ROOT = resolve(import.meta.dirname, '../..');
const OUT_DIR = join(ROOT, 'bench-results/page');
const log = (s: string) => process.stderr.write(s + '\n');

interface Build {
  readonly label: string;
  readonly dir: string;
  readonly port: number;
}

async function main(): Promise<void> {
  mkdirSync(OUT_DIR, { recursive: true });
  const builds: Build[] = [];
  if (opt('--before')) builds.push({ label: 'before', dir: resolve(opt('--before')!), port: PORT - 1 });
  const dist = join(ROOT, 'dist-bench-page');
  const measureThis = !flag('--before-only');
  if (measureThis && !flag('--no-build')) {
    log('building the app into dist-bench-page/ …');
    execFileSync('npx', ['vite', 'build', '--outDir', dist, '--emptyOutDir', '--logLevel', 'warn'], {
      cwd: ROOT,
      stdio: ['ignore', 'ignore', 'inherit'],
    });
  }
  if (WORLD_WORKER && measureThis && !flag('--no-build')) buildWorldHostPage(ROOT, dist);
  if (measureThis) builds.push({ label: builds.length ? 'after' : 'this', dir: dist, port: PORT });
  const servers = await Promise.all(builds.map((b) => serveDir(b.dir, b.port)));
  const launch = config.use?.launchOptions ?? {};
  const browser = await chromium.launch({ executablePath: launch.executablePath, args: launch.args });
  const t0 = Date.now();
  try {
    const out: Record<string, unknown> = {
      chromium: browser.version(),
      node: process.version,
      wallPerCaseS: WALL_S,
      missedFrameMs: MISSED_MS,
    };
    if (LONG) {
      const long: LongFigures[] = [];
      for (const b of builds) long.push(await longRun(browser, b, LONG_SHIPS, LONG_HOURS));
      out.long = long;
      if (!JSON_OUT) process.stdout.write(formatLong(long) + '\n');
    } else {
      const startup: BuildStartup[] = [];
      for (const b of builds) startup.push(await measureStartup(browser, b));
      const cases: CaseFigures[] = [];
      for (const n of SHIPS)
        for (const scale of SCALES)
          for (const b of builds) {
            log(`case ${b.label}: ${n} ship(s) ×${scale} …`);
            const idle = startup.find((s) => s.build === b.label)!.idle;
            cases.push(await measureCase(browser, b, n, scale, idle.p50Ms, idle.p95Ms));
            writeFileSync(join(OUT_DIR, 'partial.json'), JSON.stringify({ ...out, startup, cases }, null, 2));
          }
      out.startup = startup;
      out.cases = cases;
      if (!JSON_OUT) process.stdout.write(formatStartup(startup) + '\n\n' + formatCases(cases) + '\n');
      if (WORLD_WORKER && measureThis) {
        const wwCases = opt('--ww-cases')
          ? opt('--ww-cases')!
              .split(',')
              .map((c) => c.split('x').map(Number) as [number, number])
          : WORLD_HOST_CASES;
        const deps = { browser, port: PORT, wallS: WALL_S, frameFigures, metrics, log };
        const worldHost = await worldHostBench(deps, wwCases, Number(opt('--ww-reps') ?? 2));
        out.worldHost = worldHost;
        if (!JSON_OUT) process.stdout.write('\n' + formatWorldHost(worldHost) + '\n');
      }
    }
    out.totalWallS = Math.round((Date.now() - t0) / 1000);
    writeFileSync(join(OUT_DIR, LONG ? 'long.json' : 'last.json'), JSON.stringify(out, null, 2));
    if (JSON_OUT) process.stdout.write(JSON.stringify(out, null, 2) + '\n');
    else process.stdout.write(`\ntotal ${out.totalWallS} s; JSON in bench-results/page/\n`);
  } finally {
    await browser.close();
    for (const s of servers) s.close();
  }
}

/** A frame interval above this missed a vsync (16.7 ms at 60 Hz, with margin for rAF jitter). */
const MISSED_MS = 20;

/** Installed before the app's scripts: long tasks and the time the land is first drawn. */
function initProbe(): void {
  const w = window as unknown as { __bench: { longTasks: LongTask[]; landMs: number[]; landRes: string[] } };
  w.__bench = { longTasks: [], landMs: [], landRes: [] };
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries())
        w.__bench.longTasks.push({ startMs: e.startTime, durationMs: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    /* no long-task timing: figures stay empty */
  }
  const watch = () => {
    const map = document.getElementById('map');
    if (!map) return void requestAnimationFrame(watch);
    new MutationObserver(() => {
      const res = map.dataset.mtsLand;
      if (res && w.__bench.landRes.at(-1) !== res) {
        w.__bench.landRes.push(res);
        w.__bench.landMs.push(performance.now());
      }
    }).observe(map, { attributes: true, attributeFilter: ['data-mts-land'] });
  };
  document.addEventListener('DOMContentLoaded', watch);
}

async function openPage(
  browser: Browser,
  b: Build,
): Promise<{ page: Page; cdp: CDPSession; close(): Promise<void> }> {
  const context = await browser.newContext({
    viewport: config.use?.viewport ?? { width: 1280, height: 720 },
  });
  const page = await context.newPage();
  page.on('dialog', (d) => void d.accept());
  // tsx (esbuild, keepNames) wraps named functions in __name(): give the page a no-op one.
  await page.addInitScript({ content: 'window.__name = (f) => f;' });
  await page.addInitScript(initProbe);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.goto(`http://127.0.0.1:${b.port}/`);
  return { page, cdp, close: () => context.close() };
}

/** Waits until the detailed land is drawn and no long task has run for `quietMs` (bounded). */
async function settle(page: Page, quietMs = 1000, timeoutMs = 20_000): Promise<void> {
  await page
    .waitForFunction(() => document.getElementById('map')?.dataset.mtsLand === '10m', undefined, {
      timeout: timeoutMs,
    })
    .catch(() => log('  (the 10m land was not drawn in time; measuring anyway)'));
  await page
    .waitForFunction(
      (q) => {
        const tasks = (window as unknown as { __bench: { longTasks: LongTask[] } }).__bench.longTasks;
        const last = tasks.at(-1);
        return performance.now() - (last ? last.startMs + last.durationMs : 0) > q;
      },
      quietMs,
      { timeout: timeoutMs, polling: 100 },
    )
    .catch(() => log('  (the page did not go quiet in time)'));
}

interface FrameWindow {
  intervals: number[];
  simStartS: number;
  simEndS: number;
  wallS: number;
}

/** rAF intervals over `ms` of wall time, and the simulated time it covered. */
function collectFrames(ms: number): Promise<FrameWindow> {
  return new Promise((done) => {
    const mts = (window as unknown as { __mts: { snapshot(): { tS: number } | null } }).__mts;
    const intervals: number[] = [];
    const simStartS = mts.snapshot()?.tS ?? 0;
    const start = performance.now();
    let last = -1;
    const frame = (now: number) => {
      if (last >= 0) intervals.push(now - last);
      last = now;
      if (now - start < ms) requestAnimationFrame(frame);
      else done({ intervals, simStartS, simEndS: mts.snapshot()?.tS ?? 0, wallS: (now - start) / 1000 });
    };
    requestAnimationFrame(frame);
  });
}

async function metrics(cdp: CDPSession): Promise<Record<string, number>> {
  const r = (await cdp.send('Performance.getMetrics')) as { metrics: { name: string; value: number }[] };
  return Object.fromEntries(r.metrics.map((m) => [m.name, m.value]));
}

async function measureStartup(browser: Browser, b: Build): Promise<BuildStartup> {
  log(`start-up ${b.label}: cold load, idle page, early Start …`);
  // Cold load (a fresh context: empty cache and storage).
  const cold = await openPage(browser, b);
  await settle(cold.page);
  const probe = await cold.page.evaluate(
    () =>
      (window as unknown as { __bench: { longTasks: LongTask[]; landMs: number[]; landRes: string[] } })
        .__bench,
  );
  const landFirstMs = probe.landMs[0] ?? Number.NaN;
  const tasks = probe.longTasks;
  const interactiveMs = firstInteractiveMs(landFirstMs, tasks);
  // The idle page: the same app, nothing running.
  const m0 = await metrics(cold.cdp);
  const win = await cold.page.evaluate(collectFrames, WALL_S * 1000);
  const m1 = await metrics(cold.cdp);
  const idle = frameFigures(win.intervals, m0, m1);
  await cold.close();

  // Early Start: pressed as soon as the button answers, ×10, for WALL_S + 2 s.
  const early = await openPage(browser, b);
  await early.page.getByLabel('Time acceleration').selectOption('10');
  await early.page.getByRole('button', { name: 'Start' }).click();
  const clickedMs = await early.page.evaluate(() => performance.now());
  await early.page.waitForTimeout((WALL_S + 2) * 1000);
  const after = await early.page.evaluate(() => ({
    tS: (window as unknown as { __mts: { snapshot(): { tS: number } | null } }).__mts.snapshot()?.tS ?? 0,
    nowMs: performance.now(),
    notice: document.getElementById('notice')?.textContent ?? '',
    tasks: (window as unknown as { __bench: { longTasks: LongTask[] } }).__bench.longTasks,
  }));
  await early.close();
  const earlyTasks = after.tasks.filter((t) => t.startMs >= clickedMs);
  return {
    build: b.label,
    landFirstMs,
    land10mMs: probe.landMs[probe.landRes.indexOf('10m')] ?? Number.NaN,
    interactiveMs,
    longTaskCount: tasks.length,
    longTaskTotalMs: tasks.reduce((s, t) => s + t.durationMs, 0),
    longTaskMaxMs: Math.max(0, ...tasks.map((t) => t.durationMs)),
    idle,
    earlyStart: {
      stalledNotice: /stalled/i.test(after.notice),
      notice: after.notice,
      // ×10 from the click (the first frame after it starts the clock): what was not simulated.
      lostSimS: Math.max(0, ((after.nowMs - clickedMs) / 1000) * 10 - after.tS),
      longTaskMaxMs: Math.max(0, ...earlyTasks.map((t) => t.durationMs)),
    },
  };
}

export interface FrameFigures {
  frames: number;
  p50Ms: number;
  p95Ms: number;
  maxMs: number;
  missedShare: number;
  scriptMsPerFrame: number;
  taskMsPerFrame: number;
  layoutStyleMsPerFrame: number;
  heapMB: number;
}

function frameFigures(
  intervals: number[],
  m0: Record<string, number>,
  m1: Record<string, number>,
): FrameFigures {
  const n = Math.max(1, intervals.length);
  const d = (k: string) => ((m1[k] ?? 0) - (m0[k] ?? 0)) * 1000;
  return {
    frames: intervals.length,
    p50Ms: percentile(intervals, 50),
    p95Ms: percentile(intervals, 95),
    maxMs: Math.max(0, ...intervals),
    missedShare: intervals.filter((x) => x > MISSED_MS).length / n,
    scriptMsPerFrame: d('ScriptDuration') / n,
    taskMsPerFrame: d('TaskDuration') / n,
    layoutStyleMsPerFrame: (d('LayoutDuration') + d('RecalcStyleDuration')) / n,
    heapMB: (m1.JSHeapUsedSize ?? 0) / 1048576,
  };
}

/** Loads the generated scenario of `n` ships through the page's input, views the fleet, starts at `scale`. */
async function startScenario(page: Page, n: number, scale: number): Promise<void> {
  const file = join(OUT_DIR, `scenario-${n}.json`);
  writeFileSync(file, JSON.stringify(benchScenario(n)));
  await page.locator('input[type=file]').first().setInputFiles(file);
  await page.waitForFunction(
    () => /Loaded/.test(document.getElementById('notice')?.textContent ?? ''),
    undefined,
    {
      timeout: 120_000,
    },
  );
  await page.evaluate(
    (c) =>
      (window as unknown as { __mts: { map(): { setView(p: object, z: number): void } } }).__mts
        .map()
        .setView(c, 11),
    { lat: BENCH_CENTER.latDeg, lng: BENCH_CENTER.lngDeg },
  );
  await page.getByRole('button', { name: 'Start' }).click({ timeout: 120_000 });
  await page.getByLabel('Time acceleration').selectOption(String(scale), { timeout: 120_000 });
  await page.waitForFunction(
    (k) =>
      ((window as unknown as { __mts: { snapshot(): { ships: unknown[] } | null } }).__mts.snapshot()?.ships
        .length ?? 0) >= k,
    n,
    { timeout: 120_000 },
  );
}

async function measureCase(
  browser: Browser,
  b: Build,
  n: number,
  scale: number,
  idleP50: number,
  idleP95: number,
): Promise<CaseFigures> {
  const { page, cdp, close } = await openPage(browser, b);
  try {
    await settle(page);
    try {
      await startScenario(page, n, scale);
    } catch (e) {
      // A page that cannot even start the case (frozen) is a figure too: say so and go on.
      const error = (e as Error).message.split('\n')[0];
      log(`  could not start: ${error}`);
      return {
        build: b.label,
        ships: n,
        scale,
        ...frameFigures([], {}, {}),
        p50Ratio: NaN,
        p95Ratio: NaN,
        achievedScale: NaN,
        error,
      };
    }
    await page.waitForTimeout(1000);
    if (PROFILE) await startProfiling(cdp);
    const m0 = await metrics(cdp);
    const e0 = await encounterStats(page);
    const win = await page.evaluate(collectFrames, WALL_S * 1000);
    const m1 = await metrics(cdp);
    const e1 = await encounterStats(page);
    const f = frameFigures(win.intervals, m0, m1);
    const profile = PROFILE ? await stopProfiling(cdp, `${b.label}-${n}x${scale}`) : undefined;
    return {
      build: b.label,
      ships: n,
      scale,
      ...f,
      p50Ratio: f.p50Ms / idleP50,
      p95Ratio: f.p95Ms / idleP95,
      achievedScale: (win.simEndS - win.simStartS) / win.wallS,
      ...(e0 && e1
        ? {
            encounters: {
              checks: e1.checks - e0.checks,
              skipped: e1.skipped - e0.skipped,
              lastCheckMs: e1.lastCheckMs,
            },
          }
        : {}),
      ...(profile ? { profile } : {}),
    };
  } finally {
    await close();
  }
}

/** The encounter worker's counters (null on a build without one). */
function encounterStats(
  page: Page,
): Promise<{ checks: number; skipped: number; lastCheckMs: number } | null> {
  return page.evaluate(() => {
    type Stats = { encounterStats?(): { checks: number; skipped: number; lastCheckMs: number } };
    // The debug handle's traffic view; an earlier build (--before) had it as window.__mtsTraffic.
    const w = window as unknown as { __mts?: { traffic?: Stats }; __mtsTraffic?: Stats };
    const t = w.__mts?.traffic ?? w.__mtsTraffic;
    return t?.encounterStats ? t.encounterStats() : null;
  });
}

async function startProfiling(cdp: CDPSession): Promise<void> {
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
  await cdp.send('HeapProfiler.enable');
  await cdp.send('HeapProfiler.startSampling', { samplingInterval: 16384 });
  await cdp.send('Profiler.start');
}

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number };
  hitCount?: number;
  selfSize?: number;
  children?: (ProfileNode | number)[];
}

/** Top self-time functions and top allocating functions of the window. */
async function stopProfiling(cdp: CDPSession, name: string): Promise<{ cpu: string[]; alloc: string[] }> {
  const { profile } = (await cdp.send('Profiler.stop')) as {
    profile: { nodes: ProfileNode[]; startTime: number; endTime: number; samples: number[] };
  };
  const sampling = (await cdp.send('HeapProfiler.stopSampling')) as { profile: { head: ProfileNode } };
  writeFileSync(join(OUT_DIR, `${name}.cpuprofile`), JSON.stringify(profile));
  const usPerSample = (profile.endTime - profile.startTime) / Math.max(1, profile.samples.length);
  const label = (c: ProfileNode['callFrame']) =>
    `${c.functionName || '(anonymous)'} ${c.url.split('/').pop() ?? ''}:${c.lineNumber + 1}`;
  const self = new Map<string, number>();
  for (const node of profile.nodes) {
    const k = label(node.callFrame);
    self.set(k, (self.get(k) ?? 0) + (node.hitCount ?? 0) * usPerSample);
  }
  const total = [...self.values()].reduce((a, b) => a + b, 0);
  const cpu = [...self.entries()]
    .sort((a, b) => b[1] - a[1])
    .slice(0, 12)
    .map(([k, us]) => `${((100 * us) / total).toFixed(1)}% ${k}`);
  const alloc = new Map<string, number>();
  const walk = (node: ProfileNode) => {
    const k = label(node.callFrame);
    alloc.set(k, (alloc.get(k) ?? 0) + (node.selfSize ?? 0));
    for (const c of node.children ?? []) if (typeof c === 'object') walk(c);
  };
  walk(sampling.profile.head);
  const wallS = (profile.endTime - profile.startTime) / 1e6;
  const allocList = [...alloc.entries()]
    .sort((a, b) => b[1] - a[1])
    .slice(0, 8)
    .map(([k, bytes]) => `${(bytes / 1048576 / wallS).toFixed(2)} MB/s ${k}`);
  return { cpu, alloc: allocList };
}

/** One long run at ×100: per simulated hour, frame p50/p95 and heap (sampled, and after a forced GC). */
async function longRun(browser: Browser, b: Build, n: number, hours: number): Promise<LongFigures> {
  log(`long run ${b.label}: ${n} ship(s) ×100 for ${hours} simulated h (${hours * 36} s wall) …`);
  const { page, cdp, close } = await openPage(browser, b);
  try {
    await settle(page);
    await startScenario(page, n, 100);
    await page.evaluate(() => {
      const w = window as unknown as { __mts: { snapshot(): { tS: number } | null }; __long: number[] };
      w.__long = [];
      let last = -1;
      const frame = (now: number) => {
        if (last >= 0) w.__long.push(w.__mts.snapshot()?.tS ?? 0, now - last);
        last = now;
        requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    });
    const perHour: LongFigures['hours'] = [];
    const simNow = () =>
      page.evaluate(
        () =>
          (window as unknown as { __mts: { snapshot(): { tS: number } | null } }).__mts.snapshot()?.tS ?? 0,
      );
    let heapSamples: number[] = [];
    let m0 = await metrics(cdp);
    const snapshots: { label: string; summary: HeapSummary }[] = [];
    for (let h = 0; h <= hours; h++) {
      // hour 0: the first HOUR0_S simulated seconds (the reference before anything has filled up)
      while ((await simNow()) < (h === 0 ? HOUR0_S : h * 3600)) {
        heapSamples.push(((await metrics(cdp)).JSHeapUsedSize ?? 0) / 1048576);
        await page.waitForTimeout(2000);
      }
      const frames = await page.evaluate(() => {
        const w = window as unknown as { __long: number[] };
        const out = w.__long;
        w.__long = [];
        return out;
      });
      const intervals: number[] = [];
      for (let i = 1; i < frames.length; i += 2) intervals.push(frames[i]);
      // main-thread time per frame over the hour (CPU spent, less moved by a loaded machine than rAF gaps)
      const m1 = await metrics(cdp);
      const perFrame = (k: string) => (((m1[k] ?? 0) - (m0[k] ?? 0)) * 1000) / Math.max(1, intervals.length);
      await cdp.send('HeapProfiler.collectGarbage');
      const gcHeap = ((await metrics(cdp)).JSHeapUsedSize ?? 0) / 1048576;
      const usage = (await cdp.send('Runtime.getHeapUsage')) as { backingStorageSize?: number };
      perHour.push({
        hour: h,
        frames: intervals.length,
        p50Ms: percentile(intervals, 50),
        p95Ms: percentile(intervals, 95),
        heapMeanMB: heapSamples.reduce((a, x) => a + x, 0) / Math.max(1, heapSamples.length),
        heapMaxMB: Math.max(0, ...heapSamples),
        heapAfterGcMB: gcHeap,
        trailVertices: await page.evaluate(() =>
          (window as unknown as { __mts: { map(): { trailVertexCount(i: number): number } } }).__mts
            .map()
            .trailVertexCount(0),
        ),
        chartPoints: await page.evaluate(() =>
          (window as unknown as { __mts: { chartPoints(c: string): number } }).__mts.chartPoints('heading'),
        ),
        buffersAfterGcMB: (usage.backingStorageSize ?? Number.NaN) / 1048576,
        scriptMsPerFrame: perFrame('ScriptDuration'),
        taskMsPerFrame: perFrame('TaskDuration'),
        recordedRows: await page.evaluate(
          () => (window as unknown as { __mts: { recordedRows?(): number } }).__mts.recordedRows?.() ?? -1,
        ),
      });
      if (HEAP_SNAPSHOTS && (h === 0 || h === 1 || h === hours)) {
        const path = join(OUT_DIR, `long-${b.label}-hour${h}.heapsnapshot`);
        snapshots.push({ label: `hour ${h}`, summary: await takeHeapSnapshot(cdp, path) });
        log(`  heap snapshot: ${path}`);
      }
      heapSamples = [];
      m0 = await metrics(cdp);
      log(`  hour ${h}: p95 ${perHour.at(-1)!.p95Ms.toFixed(1)} ms, heap after GC ${gcHeap.toFixed(1)} MB`);
    }
    const heapDiffs: string[] = [];
    const [s0, s1] = snapshots;
    const end = snapshots.at(-1);
    if (s0 && s1) heapDiffs.push(formatHeapDiff(s0.label, s0.summary, s1.label, s1.summary));
    if (s0 && end && end !== s1) heapDiffs.push(formatHeapDiff(s0.label, s0.summary, end.label, end.summary));
    if (s1 && end && end !== s1) heapDiffs.push(formatHeapDiff(s1.label, s1.summary, end.label, end.summary));
    return {
      build: b.label,
      ships: n,
      scale: 100,
      hours: perHour,
      ...(heapDiffs.length ? { heapDiffs } : {}),
    };
  } finally {
    await close();
  }
}

await main();
