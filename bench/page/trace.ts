/**
 * `npx tsx bench/page/trace.ts` — where one case's frame time goes (a diagnosis aid beside
 * bench:page, not a benchmark: the figures are shares of one window, not ratios to an idle page).
 *
 * Builds the app with source maps (vite build --sourcemap → dist-trace/), serves it, starts the
 * same generated scenario as bench:page (--ships N, --scales S; default 1000 × 10), and records:
 *  1. a Chrome trace (devtools.timeline, v8, blink, cc, gpu, viz) for --wall seconds: per thread,
 *     the self time of each trace event name, in ms per frame of the window (the main thread's
 *     "native" time split into paint, raster, style, layout, GC, message handling, …);
 *  2. a CPU profile for the same length, mapped through the source maps: self time per source
 *     file and function, and time per source file counted once per sample on the stack
 *     (native calls such as stroke/fill count for the JS that called them).
 * Options: --port N (default 4301), --ships N, --scales S, --wall S (default 4), --no-build,
 * --dir DIR (a prebuilt folder with source maps instead of dist-trace/), --top K (rows per table),
 * --categories a,b (more trace categories, e.g. disabled-by-default-skia), --css TEXT (a style
 * sheet added to the page before the case: try a layer split without a rebuild), --canvases (2D
 * context calls per second per canvas, before the trace), --cpu (CPU ms per wall second per thread
 * from /proc, --cpu-rounds N windows; --cpu-only: no trace and profile after it).
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { chromium, type Page } from '@playwright/test';
import { SourceMapConsumer } from 'source-map-js';
import config from '../../playwright.config';
import { benchScenario, BENCH_CENTER } from './scenario';
import { serveDir } from './server';

const argv = process.argv.slice(2);
const opt = (name: string): string | undefined => {
  const i = argv.indexOf(name);
  return i >= 0 && argv[i + 1] && !argv[i + 1].startsWith('--') ? argv[i + 1] : undefined;
};
const SHIPS = Number(opt('--ships') ?? 1000);
const SCALE = Number(opt('--scales') ?? 10);
const WALL_S = Number(opt('--wall') ?? 4);
const PORT = Number(opt('--port') ?? 4301);
const TOP = Number(opt('--top') ?? 25);
const ROOT = resolve(import.meta.dirname, '../..');
const OUT_DIR = join(ROOT, 'bench-results/page');
const DIR = resolve(opt('--dir') ?? join(ROOT, 'dist-trace'));
const log = (s: string) => process.stderr.write(s + '\n');

const CATEGORIES = [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'disabled-by-default-devtools.timeline.frame',
  'toplevel',
  'blink',
  'cc',
  'gpu',
  'viz',
  'v8',
  'disabled-by-default-v8.gc',
  'blink.user_timing',
  ...(opt('--categories') ?? '').split(',').filter(Boolean),
].join(',');

interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
  dur?: number;
  pid: number;
  tid: number;
  args?: { name?: string };
}

async function main(): Promise<void> {
  mkdirSync(OUT_DIR, { recursive: true });
  if (!argv.includes('--no-build') && !opt('--dir')) {
    log('building the app with source maps into dist-trace/ …');
    execFileSync(
      'npx',
      ['vite', 'build', '--sourcemap', '--outDir', DIR, '--emptyOutDir', '--logLevel', 'warn'],
      {
        cwd: ROOT,
        stdio: ['ignore', 'ignore', 'inherit'],
      },
    );
  }
  const server = await serveDir(DIR, PORT);
  const launch = config.use?.launchOptions ?? {};
  const browser = await chromium.launch({ executablePath: launch.executablePath, args: launch.args });
  try {
    const context = await browser.newContext({
      viewport: config.use?.viewport ?? { width: 1280, height: 720 },
    });
    const page = await context.newPage();
    page.on('dialog', (d) => void d.accept());
    await page.addInitScript({ content: 'window.__name = (f) => f;' });
    if (argv.includes('--canvases')) await page.addInitScript(countCanvasCalls);
    const cdp = await context.newCDPSession(page);
    await page.goto(`http://127.0.0.1:${PORT}/`);
    await page.waitForFunction(() => document.getElementById('map')?.dataset.mtsLand === '10m', undefined, {
      timeout: 30_000,
    });
    if (opt('--css')) await page.addStyleTag({ content: opt('--css') });
    await startScenario(page, SHIPS, SCALE);
    await page.waitForTimeout(1500);

    if (argv.includes('--canvases')) {
      await page.evaluate(() =>
        (window as unknown as { __canvasCalls: Map<unknown, unknown> }).__canvasCalls.clear(),
      );
      const win0 = await page.evaluate(countFrames, WALL_S * 1000);
      process.stdout.write(`Canvas calls per second (${win0.frames} frames):\n`);
      for (const line of await page.evaluate(canvasReport, win0.wallMs)) process.stdout.write(`  ${line}\n`);
      process.stdout.write('\n');
    }
    if (argv.includes('--cpu')) {
      process.stdout.write((await cpuTable(browser, page, Number(opt('--cpu-rounds') ?? 1))) + '\n\n');
      if (argv.includes('--cpu-only')) return void (await context.close());
    }
    log(`tracing ${SHIPS} × ${SCALE} for ${WALL_S} s …`);
    await browser.startTracing(page, { categories: CATEGORIES.split(',') });
    const win = await page.evaluate(countFrames, WALL_S * 1000);
    const buf = await browser.stopTracing();
    writeFileSync(join(OUT_DIR, `trace-${SHIPS}x${SCALE}.json`), buf);
    const trace = JSON.parse(buf.toString()) as { traceEvents: TraceEvent[] };
    process.stdout.write(traceTable(trace.traceEvents, win.frames, win.wallMs) + '\n\n');
    process.stdout.write(frameTable(trace.traceEvents) + '\n\n');

    log(`profiling ${SHIPS} × ${SCALE} for ${WALL_S} s …`);
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
    const win2 = await page.evaluate(countFrames, WALL_S * 1000);
    const { profile } = (await cdp.send('Profiler.stop')) as { profile: CpuProfile };
    writeFileSync(join(OUT_DIR, `trace-${SHIPS}x${SCALE}.cpuprofile`), JSON.stringify(profile));
    process.stdout.write(profileTables(profile, win2.frames) + '\n');
    await context.close();
  } finally {
    await browser.close();
    server.close();
  }
}

/** rAF frames over `ms` of wall time (0: none, returns at once). */
function countFrames(ms: number): Promise<{ frames: number; wallMs: number }> {
  return new Promise((done) => {
    if (ms <= 0) return done({ frames: 0, wallMs: 0 });
    const start = performance.now();
    let frames = 0;
    const frame = (now: number) => {
      frames++;
      if (now - start < ms) requestAnimationFrame(frame);
      else done({ frames, wallMs: now - start });
    };
    requestAnimationFrame(frame);
  });
}

interface ThreadCpu {
  readonly pid: number;
  readonly name: string;
  readonly ms: number;
}

/** CPU time so far of every thread of the browser's processes, from /proc (Linux), ms. */
async function threadCpu(browser: import('@playwright/test').Browser): Promise<Map<string, ThreadCpu>> {
  const cdp = await browser.newBrowserCDPSession();
  const info = (await cdp.send('SystemInfo.getProcessInfo')) as {
    processInfo: { type: string; id: number }[];
  };
  await cdp.detach();
  const tick = 1000 / 100; // USER_HZ
  const out = new Map<string, ThreadCpu>();
  for (const p of info.processInfo) {
    let tids: string[] = [];
    try {
      tids = readdirSync(`/proc/${p.id}/task`);
    } catch {
      continue;
    }
    for (const tid of tids) {
      try {
        const stat = readFileSync(`/proc/${p.id}/task/${tid}/stat`, 'utf8');
        const after = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
        const comm = readFileSync(`/proc/${p.id}/task/${tid}/comm`, 'utf8').trim();
        out.set(`${p.id}/${tid}`, {
          pid: p.id,
          name: `${p.type}/${comm}`,
          ms: (Number(after[11]) + Number(after[12])) * tick,
        });
      } catch {
        /* the thread ended */
      }
    }
  }
  return out;
}

/**
 * CPU time per wall second of each thread kind over --wall seconds (the renderer's main thread,
 * its compositor and raster workers, the encounter worker, the GPU process's compositor): CPU the
 * page needs, which a loaded machine stretches far less than frame intervals. Also the window's
 * frame intervals, for context.
 */
async function cpuTable(
  browser: import('@playwright/test').Browser,
  page: Page,
  rounds: number,
): Promise<string> {
  const sums = new Map<string, number[]>();
  const frames: string[] = [];
  for (let r = 0; r < rounds; r++) {
    const c0 = await threadCpu(browser);
    const t0 = Date.now();
    const win = await page.evaluate(collectIntervals, WALL_S * 1000);
    const c1 = await threadCpu(browser);
    const wallS = (Date.now() - t0) / 1000;
    const by = new Map<string, number>();
    for (const [k, v] of c1) by.set(v.name, (by.get(v.name) ?? 0) + (v.ms - (c0.get(k)?.ms ?? 0)) / wallS);
    for (const [name, ms] of by) (sums.get(name) ?? (sums.set(name, []), sums.get(name)!)).push(ms);
    const sorted = [...win].sort((a, b) => a - b);
    const q = (p: number) =>
      sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))] ?? NaN;
    frames.push(
      `${win.length} frames, p50 ${q(50).toFixed(1)} / p95 ${q(95).toFixed(1)} ms, > 20 ms ${((100 * win.filter((x) => x > 20).length) / Math.max(1, win.length)).toFixed(0)} %`,
    );
  }
  const lines = [
    `CPU ms per wall second by thread (${rounds} × ${WALL_S} s; mean, then each round): ${frames.join('; ')}`,
  ];
  const rows = [...sums.entries()]
    .map(([name, v]) => ({ name, v, mean: v.reduce((a, b) => a + b, 0) / v.length }))
    .filter((r) => r.mean >= 1)
    .sort((a, b) => b.mean - a.mean);
  for (const r of rows)
    lines.push(
      `  ${r.mean.toFixed(0).padStart(6)}  ${r.name.padEnd(44)} ${r.v.map((x) => x.toFixed(0)).join(' ')}`,
    );
  lines.push(
    `  ${rows
      .reduce((a, r) => a + r.mean, 0)
      .toFixed(0)
      .padStart(6)}  all threads`,
  );
  return lines.join('\n');
}

/** rAF intervals over `ms` of wall time. */
function collectIntervals(ms: number): Promise<number[]> {
  return new Promise((done) => {
    const out: number[] = [];
    const start = performance.now();
    let last = -1;
    const frame = (now: number) => {
      if (last >= 0) out.push(now - last);
      last = now;
      if (now - start < ms) requestAnimationFrame(frame);
      else done(out);
    };
    requestAnimationFrame(frame);
  });
}

/** Counts 2D-context calls per canvas (installed before the app's scripts). */
function countCanvasCalls(): void {
  const calls = new Map<HTMLCanvasElement | OffscreenCanvas, Record<string, number>>();
  (window as unknown as { __canvasCalls: typeof calls }).__canvasCalls = calls;
  const proto = CanvasRenderingContext2D.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
  for (const name of ['clearRect', 'fill', 'stroke', 'fillText', 'drawImage', 'fillRect', 'strokeText']) {
    const orig = proto[name];
    proto[name] = function (this: CanvasRenderingContext2D, ...a: unknown[]) {
      const c = calls.get(this.canvas) ?? (calls.set(this.canvas, {}), calls.get(this.canvas)!);
      c[name] = (c[name] ?? 0) + 1;
      return orig.apply(this, a);
    };
  }
}

function canvasReport(wallMs: number): string[] {
  const calls = (window as unknown as { __canvasCalls: Map<HTMLCanvasElement, Record<string, number>> })
    .__canvasCalls;
  return [...calls.entries()].map(([c, k]) => {
    const where = c.isConnected
      ? `${c.className || '(no class)'} in ${c.parentElement?.className.split(' ')[0] ?? '?'}`
      : '(offscreen)';
    const per = Object.entries(k)
      .map(([n, v]) => `${n} ${((v * 1000) / wallMs).toFixed(1)}`)
      .join(', ');
    return `${c.width}×${c.height} ${where}: ${per}`;
  });
}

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
}

/** Per thread: self time per event name, ms per frame (nested events subtract from their parent). */
function traceTable(events: TraceEvent[], frames: number, wallMs: number): string {
  const threadName = new Map<string, string>();
  const procName = new Map<number, string>();
  for (const e of events) {
    if (e.ph === 'M' && e.name === 'thread_name') threadName.set(`${e.pid}:${e.tid}`, e.args?.name ?? '?');
    if (e.ph === 'M' && e.name === 'process_name') procName.set(e.pid, e.args?.name ?? '?');
  }
  // Intervals per thread from complete (X) and begin/end (B/E) events.
  const byThread = new Map<string, { s: number; e: number; name: string }[]>();
  const open = new Map<string, { ts: number; name: string }[]>();
  for (const e of events) {
    const k = `${e.pid}:${e.tid}`;
    const list = byThread.get(k) ?? (byThread.set(k, []), byThread.get(k)!);
    if (e.ph === 'X' && e.dur !== undefined) list.push({ s: e.ts, e: e.ts + e.dur, name: e.name });
    else if (e.ph === 'B') (open.get(k) ?? (open.set(k, []), open.get(k)!)).push({ ts: e.ts, name: e.name });
    else if (e.ph === 'E') {
      const b = open.get(k)?.pop();
      if (b) list.push({ s: b.ts, e: e.ts, name: b.name });
    }
  }
  const lines: string[] = [
    `Trace: ${frames} frames in ${(wallMs / 1000).toFixed(1)} s (${(wallMs / Math.max(1, frames)).toFixed(1)} ms/frame); self time per event, ms per frame`,
  ];
  const threads = [...byThread.entries()]
    .map(([k, list]) => ({ k, list, busy: selfTimes(list) }))
    .map((t) => ({ ...t, total: [...t.busy.values()].reduce((a, b) => a + b, 0) }))
    .filter((t) => t.total > 0)
    .sort((a, b) => b.total - a.total)
    .slice(0, 8);
  for (const t of threads) {
    const pid = Number(t.k.split(':')[0]);
    lines.push(
      '',
      `${procName.get(pid) ?? pid} / ${threadName.get(t.k) ?? t.k}: ${(t.total / 1000 / frames).toFixed(2)} ms/frame of events (${((100 * t.total) / 1000 / wallMs).toFixed(0)} % of wall)`,
    );
    for (const [name, us] of [...t.busy.entries()].sort((a, b) => b[1] - a[1]).slice(0, TOP))
      lines.push(`  ${(us / 1000 / frames).toFixed(3).padStart(8)}  ${name}`);
  }
  return lines.join('\n');
}

/** What a main-thread event's self time counts as: the nearest classifying ancestor (or itself). */
const CLASSES: [RegExp, string][] = [
  [/^FireAnimationFrame$/, 'rAF callbacks'],
  [/^TimerFire$/, 'timers'],
  [/^HandlePostMessage$/, 'worker messages'],
  [/^EventDispatch$|handleMouse|HitTest/, 'input events/hit tests'],
  [/^V8\.GC|GC$|^MinorGC|^MajorGC/, 'GC'],
  [/DoUpdateLayers|ProduceCanvasResource|FinalizeFrame|SkCanvas/, 'canvas raster (commit)'],
  [/BeginMainFrame::commit|^Commit$/, 'commit'],
  [/UpdateLayoutTree|recalcStyle|updateStyle|[Ll]ayout|ShapeText/, 'style+layout'],
  [/Paint|Layerize|CompositingInputs|PaintArtifact/, 'paint'],
];

/** Per main frame (BeginMainFrame to the next): where the main thread's time went, long vs on-time frames. */
function frameTable(events: TraceEvent[]): string {
  const threadName = new Map<string, string>();
  for (const e of events)
    if (e.ph === 'M' && e.name === 'thread_name') threadName.set(`${e.pid}:${e.tid}`, e.args?.name ?? '?');
  const main = [...threadName.entries()].find(([, n]) => n === 'CrRendererMain')?.[0];
  const xs = events
    .filter((e) => `${e.pid}:${e.tid}` === main && e.ph === 'X' && e.dur !== undefined)
    .sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);
  const starts = xs.filter((e) => e.name === 'ProxyMain::BeginMainFrame').map((e) => e.ts);
  if (starts.length < 3) return 'Frames: too few BeginMainFrame events';
  // Self time per event, classified by the nearest classifying ancestor.
  const classify = (n: string) => CLASSES.find(([re]) => re.test(n))?.[1];
  const stack: { e: TraceEvent; end: number; cls: string; child: number }[] = [];
  const slices: { ts: number; us: number; cls: string }[] = [];
  const close = (x: (typeof stack)[number]) =>
    slices.push({ ts: x.e.ts, us: Math.max(0, x.end - x.e.ts - x.child), cls: x.cls });
  for (const e of xs) {
    while (stack.length && stack.at(-1)!.end <= e.ts) close(stack.pop()!);
    const parent = stack.at(-1);
    const end = parent ? Math.min(e.ts + e.dur!, parent.end) : e.ts + e.dur!;
    if (parent) parent.child += end - e.ts;
    const own = classify(e.name);
    // A classified subtree keeps its class (JS in a timer is "timers"), except raster/GC inside it.
    const cls =
      parent && parent.cls !== 'other' && own !== 'GC' && own !== 'canvas raster (commit)'
        ? parent.cls
        : (own ?? 'other');
    stack.push({ e, end, cls, child: 0 });
  }
  while (stack.length) close(stack.pop()!);
  const frames = starts.slice(0, -1).map((s, i) => ({ s, e: starts[i + 1], by: new Map<string, number>() }));
  let fi = 0;
  for (const sl of slices.sort((a, b) => a.ts - b.ts)) {
    while (fi < frames.length && sl.ts >= frames[fi].e) fi++;
    if (fi >= frames.length) break;
    if (sl.ts < frames[fi].s) continue;
    frames[fi].by.set(sl.cls, (frames[fi].by.get(sl.cls) ?? 0) + sl.us);
  }
  const groups = [
    { name: 'on time (≤ 20 ms)', list: frames.filter((f) => f.e - f.s <= 20_000) },
    { name: 'late (> 20 ms)', list: frames.filter((f) => f.e - f.s > 20_000) },
  ];
  const classes = [...new Set(frames.flatMap((f) => [...f.by.keys()]))].sort();
  const lines = [
    `Main frames: ${frames.length}; main-thread self time per frame by kind, ms (mean of the group)`,
  ];
  lines.push(
    `  ${'kind'.padEnd(26)}${groups.map((g) => `${g.name} ×${g.list.length}`.padStart(26)).join('')}`,
  );
  for (const c of [...classes, 'TOTAL busy', 'interval']) {
    const cells = groups.map((g) => {
      const n = Math.max(1, g.list.length);
      const sum = g.list.reduce((a, f) => {
        if (c === 'interval') return a + (f.e - f.s);
        if (c === 'TOTAL busy') return a + [...f.by.values()].reduce((x, y) => x + y, 0);
        return a + (f.by.get(c) ?? 0);
      }, 0);
      return (sum / n / 1000).toFixed(2).padStart(26);
    });
    lines.push(`  ${c.padEnd(26)}${cells.join('')}`);
  }
  return lines.join('\n');
}

function selfTimes(list: { s: number; e: number; name: string }[]): Map<string, number> {
  const sorted = [...list].sort((a, b) => a.s - b.s || b.e - a.e);
  const self = new Map<string, number>();
  const stack: { s: number; e: number; name: string; child: number }[] = [];
  const close = (x: { s: number; e: number; name: string; child: number }) =>
    self.set(x.name, (self.get(x.name) ?? 0) + Math.max(0, x.e - x.s - x.child));
  for (const ev of sorted) {
    while (stack.length && stack.at(-1)!.e <= ev.s) close(stack.pop()!);
    const parent = stack.at(-1);
    const end = parent ? Math.min(ev.e, parent.e) : ev.e;
    if (parent) parent.child += end - ev.s;
    stack.push({ s: ev.s, e: end, name: ev.name, child: 0 });
  }
  while (stack.length) close(stack.pop()!);
  return self;
}

interface CpuProfile {
  nodes: {
    id: number;
    callFrame: { functionName: string; url: string; lineNumber: number; columnNumber: number };
    children?: number[];
  }[];
  samples: number[];
  timeDeltas: number[];
}

/** Self time per mapped function, and per source file with native callees counted for the caller. */
function profileTables(p: CpuProfile, frames: number): string {
  const maps = new Map<string, SourceMapConsumer>();
  const assets = join(DIR, 'assets');
  for (const f of readdirSync(assets).filter((x) => x.endsWith('.js.map')))
    maps.set(
      f.replace(/\.map$/, ''),
      new SourceMapConsumer(JSON.parse(readFileSync(join(assets, f), 'utf8'))),
    );
  const parent = new Map<number, number>();
  for (const n of p.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const byId = new Map(p.nodes.map((n) => [n.id, n]));
  const where = new Map<number, { fn: string; file: string }>();
  for (const n of p.nodes) {
    const cf = n.callFrame;
    const asset = cf.url.split('/').pop() ?? '';
    const m = maps.get(asset);
    if (m) {
      const o = m.originalPositionFor({ line: cf.lineNumber + 1, column: cf.columnNumber });
      const file = (o.source ?? asset).replace(/^(\.\.\/)+/, '');
      where.set(n.id, { fn: `${o.name ?? cf.functionName ?? '?'} ${file}:${o.line}`, file });
    } else
      where.set(n.id, {
        fn: `${cf.functionName || '(anonymous)'} ${asset}`,
        file: cf.url ? asset : `(${cf.functionName || 'native'})`,
      });
  }
  const selfUs = new Map<string, number>();
  const fileUs = new Map<string, number>();
  let total = 0;
  for (let i = 0; i < p.samples.length; i++) {
    const dt = p.timeDeltas[i + 1] ?? p.timeDeltas[i] ?? 0;
    total += dt;
    const leaf = p.samples[i];
    const w = where.get(leaf)!;
    selfUs.set(w.fn, (selfUs.get(w.fn) ?? 0) + dt);
    // Per file, once per sample: native leaves (no url) go to the first JS caller.
    const seen = new Set<string>();
    for (let id: number | undefined = leaf; id !== undefined; id = parent.get(id)) {
      const n = byId.get(id)!;
      if (!n.callFrame.url && id !== leaf) continue;
      const f = where.get(id)!.file;
      if (!n.callFrame.url && id === leaf && /^\((program|idle|garbage collector|root)\)$/.test(f)) {
        seen.add(f);
        break;
      }
      if (!n.callFrame.url) continue;
      seen.add(f);
    }
    if (!seen.size) seen.add(w.file);
    for (const f of seen) fileUs.set(f, (fileUs.get(f) ?? 0) + dt);
  }
  const row = (us: number) =>
    `${((100 * us) / total).toFixed(1).padStart(5)}%  ${(us / 1000 / frames).toFixed(2).padStart(6)} ms/frame`;
  const out = [
    `CPU profile: ${frames} frames, ${(total / 1000).toFixed(0)} ms sampled`,
    '',
    'self time by function (source-mapped):',
  ];
  for (const [k, us] of [...selfUs.entries()].sort((a, b) => b[1] - a[1]).slice(0, TOP))
    out.push(`  ${row(us)}  ${k}`);
  out.push('', 'time by source file (each file once per sample; native callees count for their JS caller):');
  for (const [k, us] of [...fileUs.entries()].sort((a, b) => b[1] - a[1]).slice(0, TOP))
    out.push(`  ${row(us)}  ${k}`);
  return out.join('\n');
}

await main();
