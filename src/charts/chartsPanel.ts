/**
 * The live charts panel: "Heading vs Time" and "Rate of Turn vs Time" (with the rudder angle on
 * its own right-hand axis), one line per ship in the ship's palette colour.
 *
 * Data flow (DESIGN.md): the loop calls `record(snapshot)` with each frame's snapshot, which only
 * appends to per-ship columnar stores (bounded memory: a recent window at full resolution plus a
 * decimated full history); `render()` redraws — at most every `minRedrawMs` (100 ms: ≤ 10 Hz, a
 * redraw costs several ms and a chart cannot show 60 new pictures a second anyway; the two charts
 * take turns, so no frame pays for both, nor for a chart and another heavy view job:
 * frame/frameSlot.ts), and only if a new sample or a toggle changed the picture since the last redraw. Chart.js runs with animation
 * and parsing off, pre-built { x, y } points (`normalized`), fixed axis sizes (chartSetup.ts).
 *
 * Which ships are charted: the own ships (role "own", the default role) and the ships given to
 * `setCharted(indices)` (the selection in the Traffic table or on the map) — never all traffic
 * (but every ship of a fleet of ≤ SMALL_FLEET, a side-by-side comparison made with "Add ship"),
 * at most MAX_CHARTED ships (own ships first), so the legend stays a few entries. Only charted
 * ships are recorded: a ship charted later starts its lines then (its samples are kept while it
 * stays among the last MAX_KEPT charted ships).
 */
import type { WorldSnapshot } from '../sim/ship';
import { ownShipIndices } from '../sim/frame/frameRecord';
import {
  createLineChart,
  headingChartConfig,
  headingDataset,
  headingLabel,
  headingYAxis,
  registerChartComponents,
  rotChartConfig,
  rotDataset,
  rotLabel,
  rudderDataset,
  rudderLabel,
  type LineChart,
} from './chartSetup';
import { PointBuffer } from './pointBuffer';
import { RedrawGate } from './redrawGate';
import { frameSlot } from '../frame/frameSlot';
import { chartPng } from './chartExport';
import type { ChartCsvOptions, ChartKind, CsvShip } from './chartCsvTypes';
import { COL_HEADING_DEG, COL_ROT_DEG_PER_S, COL_RUDDER_DEG, ShipSeries } from './shipSeries';

export type ChartName = 'heading' | 'rot';

export type TimeSpan = 'window' | 'full';

export interface ChartsPanel {
  /** Stores the ships' latest samples (cheap; draws nothing). Same time as before → ignored. */
  record(snapshot: WorldSnapshot): void;
  /** Redraws if something changed; at most one redraw per animation frame. */
  render(): void;
  /** Forgets every ship and sample (e.g. on the app's Reset). */
  reset(): void;
  /** Points drawn at the last redraw on `chart` for one ship (or all ships); gaps not counted. */
  pointCount(chart: ChartName, shipIndex?: number): number;
  /**
   * Charts these ships (indices into the snapshot, e.g. the selection) besides the own ships,
   * which are always charted; MAX_CHARTED at most, own ships first. Redraws in the next frame.
   */
  setCharted(indices: readonly number[]): void;
  /** The ship indices charted now (ascending). */
  charted(): number[];
  /** Redraws done so far (for the benchmark and tests). */
  readonly redrawCount: number;
  /** The chart's data as CSV for the shown time span (chartCsv.ts: columns and rows). */
  exportCsv(chart: ChartName): string;
  /** The chart as drawn now, as a PNG (chartExport.ts). */
  exportPng(chart: ChartName): Promise<Blob>;
  /** Removes the charts and their DOM; the panel is inert afterwards. */
  destroy(): void;
}

export interface ChartsPanelOptions {
  /** Latest samples per ship kept at full resolution (the "Recent window"). Default 2400. */
  readonly windowSamples?: number;
  /** History buckets per ship before decimating further (even). Default 1024. */
  readonly historyBuckets?: number;
  /** Shortest time between two redraws, ms (default 100: ≤ 10 Hz). 0: once per animation frame. */
  readonly minRedrawMs?: number;
  /** Initial time span. Default "window". */
  readonly span?: TimeSpan;
  /**
   * The chart export, given by the page: the CSV writer (charts/chartCsv.ts) and
   * the file download (ui/download.ts). Without it the charts have no PNG/CSV buttons.
   */
  readonly exports?: {
    csv(kind: ChartKind, ships: readonly CsvShip[], o: ChartCsvOptions): string;
    download(name: string, blob: Blob): void;
  };
}

interface ShipEntry {
  readonly series: ShipSeries;
  readonly heading: PointBuffer;
  readonly rot: PointBuffer;
  readonly rudder: PointBuffer;
  labelledName: string;
}

const EMPTY_SPAN_S = 60;
const HEADING = 1;
const ROT = 2;
const BOTH = HEADING | ROT;
/** Most ships charted at once (legibility; each costs three lines and a legend entry). */
export const MAX_CHARTED = 10;
/** A fleet this small is a side-by-side comparison ("Add ship"): every ship is charted. */
export const SMALL_FLEET = 2;
/** Ships whose samples are kept (charted now or lately), so charting one again keeps its lines. */
const MAX_KEPT = 2 * MAX_CHARTED;
/** Screen pixels per min/max bucket (≤ 4 points each): lines stay ~pixel-exact, cost ∝ width. */
const PIXELS_PER_BUCKET = 2;
let instanceCount = 0;

export function createCharts(container: HTMLElement, options: ChartsPanelOptions = {}): ChartsPanel {
  registerChartComponents();
  const windowCapacity = options.windowSamples ?? 2400;
  const historyCapacity = options.historyBuckets ?? 1024;
  const minRedrawMs = options.minRedrawMs ?? 100;
  const id = `mts-charts-${++instanceCount}`;

  let span: TimeSpan = options.span ?? 'window';
  let unwrapped = false;
  /** Charts whose picture is out of date: bit 1 heading, bit 2 rate of turn. */
  let dirty = BOTH;
  let destroyed = false;
  const gate = new RedrawGate(2, minRedrawMs);
  let gateRaf = 0;
  let laterTimer = 0;
  let invalidateRaf = 0;
  let redrawCount = 0;
  const entries = new Map<number, ShipEntry>();
  /** Ships charted besides the own ships (the selection), in the order given. */
  let selected: number[] = [];
  let lastSnapshot: WorldSnapshot | null = null;
  let chartedNow: number[] = [];
  let chartedFor = -1; // ship count the charted set was computed for (−1: recompute)

  // ---- DOM ----------------------------------------------------------------------------------
  const root = document.createElement('div');
  root.className = 'mts-charts';

  const controls = document.createElement('div');
  controls.className = 'mts-charts-controls';
  controls.setAttribute('role', 'group');
  controls.setAttribute('aria-label', 'Chart options');
  const spanSet = document.createElement('fieldset');
  const spanLegend = document.createElement('legend');
  spanLegend.textContent = 'Time span';
  spanSet.append(spanLegend);
  const spanInputs: Record<TimeSpan, HTMLInputElement> = {
    window: radio(`${id}-span`, 'window', 'Recent window', spanSet),
    full: radio(`${id}-span`, 'full', 'Full run', spanSet),
  };
  spanInputs[span].checked = true;
  const unwrapLabel = document.createElement('label');
  const unwrapInput = document.createElement('input');
  unwrapInput.type = 'checkbox';
  unwrapLabel.append(unwrapInput, ' Unwrapped heading');
  controls.append(spanSet, unwrapLabel);

  const headingCanvas = chartSection('heading', 'Heading vs Time');
  const rotCanvas = chartSection('rot', 'Rate of Turn vs Time');
  root.prepend(controls);
  container.append(root);

  const headingChart: LineChart = createLineChart(headingCanvas, headingChartConfig());
  const rotChart: LineChart = createLineChart(rotCanvas, rotChartConfig());

  const onSpan = (): void => {
    span = spanInputs.full.checked ? 'full' : 'window';
    invalidate();
  };
  spanInputs.window.addEventListener('change', onSpan);
  spanInputs.full.addEventListener('change', onSpan);
  unwrapInput.addEventListener('change', () => {
    unwrapped = unwrapInput.checked;
    const scales = headingChart.options.scales;
    if (scales) scales.y = headingYAxis(unwrapped);
    invalidate();
  });

  function radio(name: string, value: TimeSpan, text: string, parent: HTMLElement): HTMLInputElement {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'radio';
    input.name = name;
    input.value = value;
    label.append(input, ` ${text}`);
    parent.append(label);
    return input;
  }

  function chartSection(key: ChartName, title: string): HTMLCanvasElement {
    const section = document.createElement('section');
    section.className = `mts-chart mts-chart-${key}`;
    const heading = document.createElement('h3');
    heading.id = `${id}-${key}-title`;
    heading.textContent = title;
    section.setAttribute('aria-labelledby', heading.id);
    const box = document.createElement('div');
    box.style.position = 'relative';
    box.style.height = 'var(--mts-chart-height, 220px)';
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', `${title} chart`);
    canvas.textContent = `${title}: a line per ship; the current values are in the Current values panel.`;
    box.append(canvas);
    // Export buttons: the picture and the numbers behind it.
    const bar = document.createElement('div');
    bar.hidden = !options.exports;
    bar.className = 'mts-chart-export';
    bar.style.cssText = 'display:flex;gap:0.3rem;font-size:0.8rem';
    for (const format of ['PNG', 'CSV'] as const) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = format;
      b.setAttribute('aria-label', `Save ${title} as ${format}`);
      b.addEventListener('click', () => void saveChart(key, format));
      bar.append(b);
    }
    const head = document.createElement('div');
    head.style.cssText = 'display:flex;align-items:center;justify-content:space-between;gap:0.5rem';
    head.append(heading, bar);
    section.append(head, box);
    root.append(section);
    return canvas;
  }

  // ---- data ---------------------------------------------------------------------------------
  function entryFor(index: number, name: string): ShipEntry {
    let e = entries.get(index);
    if (e) {
      // Most recently charted last (Map order): the oldest unused entry is dropped first.
      entries.delete(index);
      entries.set(index, e);
      return e;
    }
    e = {
      series: new ShipSeries(index, name, { windowCapacity, historyCapacity }),
      heading: new PointBuffer(),
      rot: new PointBuffer(),
      rudder: new PointBuffer(),
      labelledName: name,
    };
    entries.set(index, e);
    if (entries.size > MAX_KEPT) {
      for (const k of entries.keys()) {
        if (chartedNow.includes(k)) continue;
        entries.delete(k);
        if (entries.size <= MAX_KEPT) break;
      }
    }
    return e;
  }

  /** The charts' datasets: exactly the charted ships', in index order. */
  function syncDatasets(): void {
    headingChart.data.datasets.length = 0;
    rotChart.data.datasets.length = 0;
    for (const index of chartedNow) {
      const e = entries.get(index);
      if (!e) continue;
      const name = e.series.name;
      headingChart.data.datasets.push(headingDataset(index, name, e.heading.data));
      rotChart.data.datasets.push(rotDataset(index, name, e.rot.data));
      rotChart.data.datasets.push(rudderDataset(index, name, e.rudder.data));
      e.labelledName = name;
    }
  }

  /** The own ships (role "own", the default role), then the selected ones; MAX_CHARTED at most. */
  function chartedFrom(snapshot: WorldSnapshot): number[] {
    const count = snapshot.count;
    const out: number[] = count <= SMALL_FLEET ? [...Array(count).keys()] : ownShipIndices(snapshot);
    for (const i of selected) if (i < count && !out.includes(i)) out.push(i);
    return out.slice(0, MAX_CHARTED).sort((a, b) => a - b);
  }

  function setChartedNow(list: number[], snapshot: WorldSnapshot | null): void {
    const same = list.length === chartedNow.length && list.every((v, i) => v === chartedNow[i]);
    if (same) return;
    chartedNow = list;
    if (snapshot) for (const i of list) entryFor(i, shipAt(snapshot, i)?.name ?? `Ship ${i + 1}`);
    syncDatasets();
    invalidate();
  }

  /** The ship with `index` (only its object: a columnar snapshot builds no others). */
  function shipAt(snapshot: WorldSnapshot, index: number): WorldSnapshot['ships'][number] | undefined {
    return snapshot.ship(index);
  }

  function relabel(e: ShipEntry): void {
    const old = e.labelledName;
    const name = e.series.name;
    for (const ds of headingChart.data.datasets)
      if (ds.label === headingLabel(old)) ds.label = headingLabel(name);
    for (const ds of rotChart.data.datasets) {
      if (ds.label === rotLabel(old)) ds.label = rotLabel(name);
      else if (ds.label === rudderLabel(old)) ds.label = rudderLabel(name);
    }
    e.labelledName = name;
  }

  function record(snapshot: WorldSnapshot): void {
    if (destroyed) return;
    lastSnapshot = snapshot;
    if (chartedFor !== snapshot.count) {
      chartedFor = snapshot.count;
      setChartedNow(chartedFrom(snapshot), snapshot);
    }
    for (const index of chartedNow) {
      const ship = shipAt(snapshot, index);
      if (!ship) continue;
      const e = entries.get(index) ?? entryFor(index, ship.name);
      if (e.series.record(ship)) dirty = BOTH;
      if (e.series.name !== e.labelledName) relabel(e);
    }
  }

  function setCharted(indices: readonly number[]): void {
    if (destroyed) return;
    const list = [...new Set(indices.filter((i) => Number.isInteger(i) && i >= 0))];
    if (list.length === selected.length && list.every((v, i) => v === selected[i])) return;
    selected = list;
    chartedFor = -1;
    if (lastSnapshot) record(lastSnapshot);
  }

  /**
   * A toggle or reset changed what is shown: redraw in the next animation frame. The app's loop
   * normally redraws first (its render() sees `dirty`); this one covers a stopped loop.
   */
  function invalidate(): void {
    dirty = BOTH;
    if (invalidateRaf || destroyed) return;
    invalidateRaf = requestAnimationFrame(() => {
      invalidateRaf = 0;
      render();
    });
  }

  // ---- drawing ------------------------------------------------------------------------------
  /**
   * Redraws one out-of-date chart if the gate allows (one per animation frame, each chart ≤ once
   * per `minRedrawMs`: the two charts take turns, so no frame pays for both). A refused redraw is
   * done later — by the app's loop calling render() again, or (a stopped loop) by a timer.
   */
  function render(): void {
    if (destroyed || !dirty) return;
    // Gate bit 0 = heading, bit 1 = rate of turn: the same as HEADING (1) and ROT (2).
    const { chart, waitMs } = gate.next(performance.now(), dirty, () => frameSlot.take('charts'));
    if (chart < 0) {
      if (!laterTimer)
        laterTimer = window.setTimeout(
          () => {
            laterTimer = 0;
            gate.newFrame();
            render();
          },
          Math.max(16, waitMs),
        );
      return;
    }
    draw(chart === 0 ? HEADING : ROT);
    if (!gateRaf)
      gateRaf = requestAnimationFrame(() => {
        gateRaf = 0;
        gate.newFrame();
      });
  }

  function draw(which: typeof HEADING | typeof ROT): void {
    // The time range first (union over ships), then each line decimated to ~2 px per bucket.
    let tMin = Number.POSITIVE_INFINITY;
    let tMax = Number.NEGATIVE_INFINITY;
    const shown: ShipEntry[] = [];
    for (const index of chartedNow) {
      const e = entries.get(index);
      if (e) shown.push(e);
    }
    for (const e of shown) {
      const store = e.series.store;
      if (store.count === 0) continue;
      // A full run is shown from t = 0 (where runs start), a window from its oldest sample.
      tMin = Math.min(tMin, span === 'full' ? Math.min(0, store.firstT) : store.windowT(0));
      tMax = Math.max(tMax, store.lastT);
    }
    if (!(tMax > tMin)) {
      tMin = Number.isFinite(tMin) ? tMin : 0;
      tMax = tMin + EMPTY_SPAN_S;
    }
    const chart = which === HEADING ? headingChart : rotChart;
    const dx = bucketWidth(chart, tMin, tMax);
    const fill = span === 'full' ? 'fillHistory' : 'fillWindow';
    for (const e of shown) {
      const store = e.series.store;
      if (which === HEADING)
        e.heading[fill](store, COL_HEADING_DEG, unwrapped ? 'plain' : 'wrap360', tMin, dx);
      else {
        e.rot[fill](store, COL_ROT_DEG_PER_S, 'plain', tMin, dx);
        e.rudder[fill](store, COL_RUDDER_DEG, 'plain', tMin, dx);
      }
    }
    const x = chart.options.scales?.x;
    if (x) {
      x.min = tMin;
      x.max = tMax;
    }
    chart.update('none');
    redrawCount++;
    dirty &= ~which;
  }

  /** Time per decimation bucket: one bucket per PIXELS_PER_BUCKET of the chart's width. */
  function bucketWidth(chart: LineChart, tMin: number, tMax: number): number {
    const widthPx = chart.chartArea?.width || chart.width || 400;
    return ((tMax - tMin) * PIXELS_PER_BUCKET) / Math.max(1, widthPx);
  }

  function reset(): void {
    if (destroyed) return;
    entries.clear();
    chartedNow = [];
    chartedFor = -1;
    lastSnapshot = null;
    syncDatasets();
    invalidate();
  }

  function pointCount(chart: ChartName, shipIndex?: number): number {
    let n = 0;
    for (const index of chartedNow) {
      const e = entries.get(index);
      if (!e || (shipIndex !== undefined && index !== shipIndex)) continue;
      n += (chart === 'heading' ? e.heading : e.rot).finiteCount;
    }
    return n;
  }

  // ---- export -------------------------------------------------------------------------------
  function exportCsv(chart: ChartName): string {
    if (!options.exports) throw new Error('these charts were made without the export');
    const ships = chartedNow.flatMap((index) => {
      const e = entries.get(index);
      return e ? [{ index, name: e.series.name, store: e.series.store }] : [];
    });
    return options.exports.csv(chart, ships, { span, unwrapped });
  }

  function exportPng(chart: ChartName): Promise<Blob> {
    // Bring the picture up to date first (the gate may have held back the latest redraw).
    if (dirty & (chart === 'heading' ? HEADING : ROT)) draw(chart === 'heading' ? HEADING : ROT);
    const canvas = chart === 'heading' ? headingCanvas : rotCanvas;
    const title = chart === 'heading' ? 'Heading vs Time' : 'Rate of Turn vs Time';
    const t = lastSnapshot ? `, t = ${lastSnapshot.tS.toFixed(1)} s` : '';
    return chartPng(canvas, `${title}${t}${span === 'full' ? ' (full run)' : ''}`);
  }

  async function saveChart(chart: ChartName, format: 'PNG' | 'CSV'): Promise<void> {
    const download = options.exports?.download;
    if (!download) return;
    const name = `mts-${chart}-chart.${format.toLowerCase()}`;
    if (format === 'CSV') download(name, new Blob([exportCsv(chart)], { type: 'text/csv' }));
    else download(name, await exportPng(chart));
  }

  function destroy(): void {
    if (destroyed) return;
    destroyed = true;
    if (gateRaf) cancelAnimationFrame(gateRaf);
    if (laterTimer) window.clearTimeout(laterTimer);
    if (invalidateRaf) cancelAnimationFrame(invalidateRaf);
    headingChart.destroy();
    rotChart.destroy();
    entries.clear();
    root.remove();
  }

  return {
    record,
    render,
    reset,
    pointCount,
    setCharted,
    charted: () => [...chartedNow],
    get redrawCount() {
      return redrawCount;
    },
    exportCsv,
    exportPng,
    destroy,
  };
}
