/** Tables of the page benchmark (stable columns and order, so runs compare line by line). */
import type { FrameFigures } from './run';

export interface CaseFigures extends FrameFigures {
  build: string;
  ships: number;
  scale: number;
  p50Ratio: number;
  p95Ratio: number;
  achievedScale: number;
  profile?: { cpu: string[]; alloc: string[] };
  /** The page's encounter worker in the window: checks answered, skipped (busy), last check's worker ms. */
  encounters?: { checks: number; skipped: number; lastCheckMs: number };
  /** Set when the case could not be started (e.g. the page froze while loading). */
  error?: string;
}

export interface BuildStartup {
  build: string;
  landFirstMs: number;
  land10mMs: number;
  interactiveMs: number;
  longTaskCount: number;
  longTaskTotalMs: number;
  longTaskMaxMs: number;
  idle: FrameFigures;
  earlyStart: { stalledNotice: boolean; notice: string; lostSimS: number; longTaskMaxMs: number };
}

export interface LongHour {
  hour: number;
  frames: number;
  p50Ms: number;
  p95Ms: number;
  heapMeanMB: number;
  heapMaxMB: number;
  heapAfterGcMB: number;
  trailVertices: number;
  chartPoints: number;
  /** After the same GC: array-buffer backing stores and external strings (CDP Runtime.getHeapUsage
   * backingStorageSize), which JSHeapUsedSize leaves out — typed-array columns live there. */
  buffersAfterGcMB?: number;
  /** Rows the page's track record holds (all ships), if the build exposes it. */
  recordedRows?: number;
  /** Main-thread ms per frame over the hour: JS (CDP ScriptDuration) and all tasks (TaskDuration). */
  scriptMsPerFrame?: number;
  taskMsPerFrame?: number;
}

export interface LongFigures {
  build: string;
  ships: number;
  scale: number;
  hours: LongHour[];
  /** --heap-snapshots: the owner tables comparing hour 0, hour 1 and the end (heapSnapshot.ts). */
  heapDiffs?: string[];
}

const f1 = (x: number) => (Number.isFinite(x) ? x.toFixed(1) : '—');
const f2 = (x: number) => (Number.isFinite(x) ? x.toFixed(2) : '—');

function table(head: string[], rows: string[][]): string {
  const w = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (r: string[]) => r.map((c, i) => (i < 2 ? c.padEnd(w[i]) : c.padStart(w[i]))).join('  ');
  return [line(head), w.map((n) => '-'.repeat(n)).join('  '), ...rows.map(line)].join('\n');
}

export function formatStartup(list: BuildStartup[]): string {
  const rows = list.map((s) => [
    s.build,
    `${f1(s.idle.p50Ms)}/${f1(s.idle.p95Ms)}/${f1(s.idle.maxMs)}`,
    f1(s.idle.scriptMsPerFrame),
    f1(s.idle.heapMB),
    f1(s.landFirstMs),
    f1(s.land10mMs),
    f1(s.interactiveMs),
    `${s.longTaskCount}/${f1(s.longTaskTotalMs)}/${f1(s.longTaskMaxMs)}`,
    `${s.earlyStart.stalledNotice ? 'yes' : 'no'}, ${f1(s.earlyStart.lostSimS)} s, ${f1(s.earlyStart.longTaskMaxMs)} ms`,
  ]);
  return (
    'Start-up and idle page (ms from navigation start; long tasks > 50 ms: count/total/longest)\n' +
    table(
      [
        'build',
        'idle p50/p95/max',
        'idle JS/frame',
        'heap MB',
        'land drawn',
        '10m land',
        'interactive',
        'long tasks',
        'early Start ×10: stalled notice, sim time lost, longest task',
      ],
      rows,
    )
  );
}

export function formatCases(cases: CaseFigures[]): string {
  const rows = cases.map((c) => [
    c.build,
    `${c.ships} × ${c.scale}`,
    String(c.frames),
    f1(c.p50Ms),
    f1(c.p95Ms),
    f1(c.maxMs),
    `${(100 * c.missedShare).toFixed(0)}%`,
    f2(c.p50Ratio),
    f2(c.p95Ratio),
    f2(c.scriptMsPerFrame),
    f2(c.taskMsPerFrame),
    f2(c.layoutStyleMsPerFrame),
    f1(c.heapMB),
    c.error ? `could not start: ${c.error.slice(0, 60)}` : f1(c.achievedScale),
    c.encounters
      ? `${c.encounters.checks}/${c.encounters.skipped}/${f1(c.encounters.lastCheckMs)}`
      : 'main thread',
  ]);
  let out =
    'Frame budget per case (rAF intervals in ms; ratios to the idle page of the same build; ms/frame from CDP ScriptDuration, TaskDuration, Layout+RecalcStyle)\n' +
    table(
      [
        'build',
        'ships × scale',
        'frames',
        'p50',
        'p95',
        'max',
        '>20ms',
        'p50/idle',
        'p95/idle',
        'JS/frame',
        'task/frame',
        'layout+style',
        'heap MB',
        'sim s/wall s',
        'encounter checks/skipped/worker ms',
      ],
      rows,
    );
  for (const c of cases) {
    if (!c.profile) continue;
    out += `\n\nprofile ${c.build} ${c.ships} × ${c.scale} — self time:\n  ${c.profile.cpu.join('\n  ')}`;
    out += `\nallocations (sampled):\n  ${c.profile.alloc.join('\n  ')}`;
  }
  return out;
}

/** Least-squares line through (x, y): value at `at`. */
function linearAt(xs: number[], ys: number[], at: number): number {
  const n = xs.length;
  const mx = xs.reduce((a, b) => a + b, 0) / n;
  const my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0;
  let sxx = 0;
  for (let i = 0; i < n; i++) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) ** 2;
  }
  return sxx > 0 ? my + (sxy / sxx) * (at - mx) : my;
}

/** Heap after GC plus the array buffers (NaN when the build's run did not measure them). */
const plusBuffers = (h: LongHour) => h.heapAfterGcMB + (h.buffersAfterGcMB ?? Number.NaN);

/** End ÷ first-hour ratios, measured and extrapolated to 24 h (a line fitted to hours 2…end). */
export function longRatios(l: LongFigures): Record<string, number> {
  // hour 0 (the first simulated minutes, when measured) is a separate reference: the ratios to it
  // include the first hour's growth (histories and buffers filling up to their bounds)
  const zero = l.hours.find((x) => x.hour === 0);
  const h = l.hours.filter((x) => x.hour > 0);
  const first = h[0];
  const last = h[h.length - 1];
  const tail = h.slice(1);
  const xs = tail.map((x) => x.hour);
  const at24 = (k: 'p95Ms' | 'heapAfterGcMB') =>
    tail.length >= 2
      ? linearAt(
          xs,
          tail.map((x) => x[k]),
          24,
        ) / first[k]
      : Number.NaN;
  return {
    p95EndOverFirst: last.p95Ms / first.p95Ms,
    heapAfterGcEndOverFirst: last.heapAfterGcMB / first.heapAfterGcMB,
    heapMeanEndOverFirst: last.heapMeanMB / first.heapMeanMB,
    p95At24hOverFirst: at24('p95Ms'),
    heapAfterGcAt24hOverFirst: at24('heapAfterGcMB'),
    p95EndOverHour0: zero ? last.p95Ms / zero.p95Ms : Number.NaN,
    heapAfterGcEndOverHour0: zero ? last.heapAfterGcMB / zero.heapAfterGcMB : Number.NaN,
    scriptPerFrameEndOverFirst:
      (last.scriptMsPerFrame ?? Number.NaN) / (first.scriptMsPerFrame ?? Number.NaN),
    scriptPerFrameEndOverHour0: zero
      ? (last.scriptMsPerFrame ?? Number.NaN) / (zero.scriptMsPerFrame ?? Number.NaN)
      : Number.NaN,
    heapPlusBuffersEndOverFirst: plusBuffers(last) / plusBuffers(first),
    heapPlusBuffersEndOverHour0: zero ? plusBuffers(last) / plusBuffers(zero) : Number.NaN,
    heapPlusBuffersAt24hOverFirst:
      tail.length >= 2
        ? linearAt(
            xs,
            tail.map((x) => plusBuffers(x)),
            24,
          ) / plusBuffers(first)
        : Number.NaN,
    heapAfterGcAt24hOverHour0:
      zero && tail.length >= 2
        ? linearAt(
            tail.map((x) => x.hour),
            tail.map((x) => x.heapAfterGcMB),
            24,
          ) / zero.heapAfterGcMB
        : Number.NaN,
  };
}

/** Hour 0 of a long run: its first this many simulated seconds. */
export const HOUR0_S = 300;

export function formatLong(list: LongFigures[]): string {
  const parts: string[] = [];
  for (const l of list) {
    const rows = l.hours.map((h) => [
      l.build,
      String(h.hour),
      String(h.frames),
      f1(h.p50Ms),
      f1(h.p95Ms),
      f1(h.heapMeanMB),
      f1(h.heapMaxMB),
      f1(h.heapAfterGcMB),
      String(h.trailVertices),
      String(h.chartPoints),
      f1(h.buffersAfterGcMB ?? Number.NaN),
      f1(plusBuffers(h)),
      h.recordedRows === undefined ? '—' : String(h.recordedRows),
      f2(h.scriptMsPerFrame ?? Number.NaN),
      f2(h.taskMsPerFrame ?? Number.NaN),
    ]);
    const r = longRatios(l);
    parts.push(
      `Long run: ${l.ships} ship(s) × ${l.scale}, per simulated hour (heap: sampled every 2 s wall, and after a forced GC at the hour's end)\n` +
        table(
          [
            'build',
            'hour',
            'frames',
            'p50',
            'p95',
            'heap mean',
            'heap max',
            'heap after GC',
            'trail vertices (ship 0)',
            'chart points',
            'array buffers',
            'heap + buffers',
            'recorded rows',
            'JS/frame',
            'task/frame',
          ],
          rows,
        ) +
        `\nend ÷ first hour: p95 ${f2(r.p95EndOverFirst)}, heap after GC ${f2(r.heapAfterGcEndOverFirst)}, heap mean ${f2(r.heapMeanEndOverFirst)}` +
        `\nend ÷ hour 0 (the first ${HOUR0_S} simulated s): p95 ${f2(r.p95EndOverHour0)}, heap after GC ${f2(r.heapAfterGcEndOverHour0)}` +
        `\nextrapolated to 24 h (least-squares line through hours 2…${l.hours.at(-1)?.hour ?? 0}): p95 ${f2(r.p95At24hOverFirst)}, heap after GC ${f2(r.heapAfterGcAt24hOverFirst)} (÷ hour 0: ${f2(r.heapAfterGcAt24hOverHour0)})` +
        `\nheap + array buffers after GC: end ÷ first hour ${f2(r.heapPlusBuffersEndOverFirst)}, end ÷ hour 0 ${f2(r.heapPlusBuffersEndOverHour0)}, extrapolated to 24 h ÷ first hour ${f2(r.heapPlusBuffersAt24hOverFirst)}` +
        `\nJS ms per frame: end ÷ first hour ${f2(r.scriptPerFrameEndOverFirst)}, end ÷ hour 0 ${f2(r.scriptPerFrameEndOverHour0)}` +
        (l.heapDiffs?.length ? `\n\n${l.heapDiffs.join('\n\n')}` : ''),
    );
  }
  return parts.join('\n\n');
}
