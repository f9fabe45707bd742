/**
 * The "Trials" panel: pick a standard trial (turning circle at any rudder, port or starboard;
 * zig-zag 10°/10°, 20°/20° or custom), "Run trial" — the automatic helmsman drives it from the
 * form's start in the live view at the chosen time acceleration (Controller.startTrial, the same
 * plan as the CLI) — and, when it ends, the results table (caption "Trial results", display units,
 * IMO MSC.137(76) pass/fail per criterion); the app puts the markers on the map (app/trials/trialMap.ts).
 *
 * Below it, "Fit K′ and T′ to this run": Nomoto K-T identification (identifyKT) on the own ship's
 * recorded run, its figures in a table (caption "K-T fit") and the fitted response drawn over the
 * recorded one (heading vs time, and the track; the plots are in ktFitPlot.ts).
 */
import { readNumber } from '../form/fieldDefs';
import type { Controller, TrialEvent } from '../../app/run/controller';
import { DEFAULT_MAX_RUDDER_DEG } from '../../sim/models/rudder';
import { describeTrial, type LiveTrialResult, type TrialRequest } from '../../app/trials/liveTrial';
import { fitRecord, type KtFitOutcome } from '../../app/trials/ktFit';
import { mpsToKn, radToDeg } from '../../units/units';
import { downloadText } from '../download';
import type { InputPanel } from '../form/inputPanel';
import { plot } from './ktFitPlot';
import { imoSummary, resultRows } from './trialResults';

export interface TrialPanelDeps {
  readonly controller: Controller;
  readonly form: Pick<InputPanel, 'values'>;
  readonly notify: (message: string, kind?: 'info' | 'error') => void;
}

export interface TrialPanel {
  /** The last finished trial (read-only, for tests and the curious). */
  lastResult(): LiveTrialResult | null;
  /** The last K-T fit shown. */
  lastFit(): KtFitOutcome | null;
}

let uid = 0;

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

function labelled(labelText: string, control: HTMLInputElement | HTMLSelectElement, title = ''): HTMLElement {
  control.id ||= `trial-ctl-${++uid}`;
  const label = el('label', { htmlFor: control.id, textContent: labelText });
  if (title) {
    label.title = title;
    control.title = title;
  }
  return el('div', { className: 'field' }, label, control);
}

function options(sel: HTMLSelectElement, list: [string, string][]): HTMLSelectElement {
  for (const [value, text] of list) sel.append(el('option', { value, textContent: text }));
  return sel;
}

function numberInput(value: number): HTMLInputElement {
  return el('input', {
    type: 'text',
    inputMode: 'decimal',
    autocomplete: 'off',
    spellcheck: false,
    value: String(value),
  });
}

/** A number in (0, max], or the reason it is refused. */
function parseAngle(text: string, max: number, what: string): number | string {
  // Read as the ship form reads numbers: "1,000" is refused, not read as 1.
  const n = readNumber(text);
  if (!n.ok) return `${what}: ${n.why}`;
  const v = n.value;
  if (!(v > 0)) return `${what}: must be greater than 0 (the side is chosen separately).`;
  if (v > max) return `${what}: must be at most ${max}°.`;
  return v;
}

/** How often the running trial's progress line is rewritten, ms. */
const PROGRESS_MS = 500;

export function mountTrialPanel(container: HTMLElement, deps: TrialPanelDeps): TrialPanel {
  const { controller, form, notify } = deps;
  const root = el('div', { className: 'trial-panel' });
  root.setAttribute('role', 'group');
  root.setAttribute('aria-label', 'Trials');

  // ---- trial choice ------------------------------------------------------------------------
  const kind = options(el('select', { id: 'trial-kind' }), [
    ['turning', 'Turning circle'],
    ['zigzag', 'Zig-zag'],
    ['stopping', 'Stopping (Full Ahead → Full Astern, MMG)'],
  ]);
  // The trial ship is the form's, whose rudder limit is the default one (the plan refuses more).
  const maxDeg = DEFAULT_MAX_RUDDER_DEG;
  const rudder = numberInput(maxDeg);
  rudder.id = 'trial-rudder';
  const zz = options(el('select', { id: 'trial-zigzag' }), [
    ['10/10', '10°/10°'],
    ['20/20', '20°/20°'],
    ['custom', 'Custom δ/ψ'],
  ]);
  const zzRudder = numberInput(15);
  const zzSwitch = numberInput(15);
  const side = options(el('select', { id: 'trial-side' }), [
    ['1', 'Starboard'],
    ['-1', 'Port'],
  ]);
  const rudderRow = labelled(
    'Trial rudder angle (°)',
    rudder,
    `Turning circle rudder angle, 0–${maxDeg}° (IMO: maximum rudder, ${maxDeg}°).`,
  );
  const zzRow = labelled(
    'Zig-zag δ/ψ',
    zz,
    'Rudder angle δ / heading change ψ at which the rudder is reversed.',
  );
  const zzRudderRow = labelled(
    'Zig-zag rudder δ (°)',
    zzRudder,
    `Custom zig-zag rudder angle, 0–${maxDeg}°.`,
  );
  const zzSwitchRow = labelled(
    'Zig-zag heading switch ψ (°)',
    zzSwitch,
    'Custom heading change that reverses the rudder, 0–90°.',
  );
  const sideRow = labelled('Rudder to', side, 'Side of the (first) rudder execute.');
  const kindRow = labelled('Trial', kind, 'Standard manoeuvring trial (IMO MSC.137(76), MSC/Circ.1053).');
  const error = el('p', { className: 'field-error', id: 'trial-error' });
  error.setAttribute('aria-live', 'polite');

  const run = el('button', { type: 'button', textContent: 'Run trial', className: 'primary' });
  run.title =
    'Start the trial from the form’s position, heading and ship; the automatic helmsman steers. Set the time acceleration in the toolbar.';
  const stop = el('button', { type: 'button', textContent: 'Stop trial', disabled: true });
  stop.title = 'End the trial now; the ship sails on and the rudder is yours again.';
  const buttons = el('div', { className: 'trial-buttons' }, run, stop);
  const status = el('p', { className: 'trial-status', id: 'trial-status' });
  status.setAttribute('role', 'status');
  status.setAttribute('aria-live', 'polite');
  status.textContent =
    'Pick a trial and press Run trial. The helmsman steers; the run pauses when it is done.';

  // ---- results -----------------------------------------------------------------------------
  const resultsBox = el('div', { className: 'trial-results', hidden: true });
  const table = el('table', { className: 'result-table', id: 'trial-results-table' });
  const summary = el('p', { className: 'trial-summary' });
  const saveJson = el('button', { type: 'button', textContent: 'Download trial JSON' });
  saveJson.title = 'The metrics in SI units, as `npm run trial` prints them, with the track';
  resultsBox.append(table, summary, saveJson);

  // ---- identification ----------------------------------------------------------------------
  const fitTitle = el('h3', { textContent: 'K′/T′ identification', className: 'sub-heading' });
  const fitButton = el('button', { type: 'button', textContent: 'Fit K′ and T′ to this run' });
  fitButton.title =
    'Least-squares fit of Nomoto’s T·ṙ + r = K·(δ − δ0) to the own ship’s recorded run (a driven run or a trial).';
  const fitBox = el('div', { className: 'fit-results', hidden: true });
  const fitTable = el('table', { className: 'result-table', id: 'kt-fit-table' });
  const fitPlot = el('div', { className: 'fit-plot' });
  fitBox.append(fitTable, fitPlot);

  root.append(
    kindRow,
    rudderRow,
    zzRow,
    zzRudderRow,
    zzSwitchRow,
    sideRow,
    error,
    buttons,
    status,
    resultsBox,
    fitTitle,
    fitButton,
    fitBox,
  );
  container.append(root);

  function layout(): void {
    const turning = kind.value === 'turning';
    const stopping = kind.value === 'stopping';
    rudderRow.hidden = !turning;
    zzRow.hidden = turning || stopping;
    sideRow.hidden = stopping;
    const custom = !turning && !stopping && zz.value === 'custom';
    zzRudderRow.hidden = !custom;
    zzSwitchRow.hidden = !custom;
    sideRow.querySelector('label')!.textContent = turning ? 'Rudder to' : 'First rudder to';
  }
  kind.addEventListener('change', layout);
  zz.addEventListener('change', layout);
  layout();

  function request(): TrialRequest | string {
    const s = Number(side.value) as 1 | -1;
    if (kind.value === 'stopping') return { kind: 'stopping' };
    if (kind.value === 'turning') {
      const a = parseAngle(rudder.value, maxDeg, 'Trial rudder angle (°)');
      if (typeof a === 'string') return a;
      return { kind: 'turning', rudderDeg: s * a };
    }
    let d: number;
    let p: number;
    if (zz.value === 'custom') {
      const a = parseAngle(zzRudder.value, maxDeg, 'Zig-zag rudder δ (°)');
      if (typeof a === 'string') return a;
      const b = parseAngle(zzSwitch.value, 90, 'Zig-zag heading switch ψ (°)');
      if (typeof b === 'string') return b;
      d = a;
      p = b;
    } else [d, p] = zz.value.split('/').map(Number);
    return { kind: 'zigzag', rudderDeg: d, switchDeg: p, firstSide: s };
  }

  let last: LiveTrialResult | null = null;
  let lastFit: KtFitOutcome | null = null;
  /** While a trial runs: the loop turn (ms) its progress was last shown at (NaN: from the next turn). */
  let progressAtMs: number | null = null;
  /** The own ship's speed in the latest frame record (the stopping trial shows it). */
  let ownSpeedKn: number | null = null;
  controller.events.on('frame', ({ frame }) => (ownSpeedKn = frame.ship(0)?.speedKn ?? null));
  // On the loop's tick, every PROGRESS_MS: no timer of its own.
  controller.events.on('afterFrame', ({ nowMs }) => {
    if (progressAtMs === null) return;
    if (Number.isNaN(progressAtMs)) progressAtMs = nowMs;
    if (nowMs - progressAtMs < PROGRESS_MS) return;
    progressAtMs = nowMs;
    showProgress();
  });

  run.addEventListener('click', () => {
    const r = request();
    if (typeof r === 'string') {
      error.textContent = r;
      return;
    }
    error.textContent = '';
    controller.startTrial(form.values(), r);
  });
  stop.addEventListener('click', () => controller.stopTrial('stopped by you'));
  saveJson.addEventListener('click', () => {
    if (!last) return;
    const t = last.track;
    const out = {
      description: describeTrial(last.request),
      // Which model, which parameters (the scenario file's own form), which step: every number traceable.
      ship: last.ship,
      dtS: last.dtS,
      start: last.start,
      ...last.metrics,
      commands: last.commands.map((c) => ({ atS: c.atS, deg: radToDeg(c.rad) })),
      track: { tS: t.tS, northM: t.northM, eastM: t.eastM, headingRad: t.headingRad, speedMps: t.speedMps },
    };
    downloadText('mts-trial.json', JSON.stringify(out, null, 2) + '\n', 'application/json');
  });

  function showProgress(): void {
    const p = controller.trialProgress();
    const r = controller.activeTrial;
    if (!p || !r) return;
    const speed = r.kind === 'stopping' && ownSpeedKn !== null ? `, speed ${ownSpeedKn.toFixed(1)} kn` : '';
    status.textContent = `Running: ${describeTrial(r)}; t = ${p.tS.toFixed(0)} s, heading change ${Math.abs(
      p.headingChangeDeg,
    ).toFixed(0)}°${speed}. The helmsman has the helm.`;
  }

  controller.onTrialEvent((e: TrialEvent) => {
    progressAtMs = null;
    if (e.type === 'started') {
      stop.disabled = false;
      resultsBox.hidden = true;
      last = null;
      status.textContent = `Running: ${describeTrial(e.request)}. The helmsman has the helm.`;
      progressAtMs = NaN;
    } else if (e.type === 'cancelled') {
      stop.disabled = true;
      status.textContent = `Trial ${e.reason}: ${describeTrial(e.request)}. No results.`;
    } else {
      stop.disabled = true;
      last = e.result;
      renderResults(e.result);
      status.textContent = `Finished: ${describeTrial(e.result.request)} (${e.result.track.tS
        .at(-1)!
        .toFixed(0)} s simulated). The run is paused; Resume sails on with the rudder yours.`;
    }
  });

  function renderResults(r: LiveTrialResult): void {
    table.replaceChildren();
    table.append(el('caption', { textContent: 'Trial results' }));
    const head = el('tr');
    for (const h of ['Quantity', 'Value', 'IMO MSC.137(76) limit', 'IMO'])
      head.append(el('th', { scope: 'col', textContent: h }));
    table.append(el('thead', {}, head));
    const body = el('tbody');
    for (const row of resultRows(r)) {
      const tr = el('tr');
      tr.append(el('th', { scope: 'row', textContent: row.quantity }), el('td', { textContent: row.value }));
      const lim = el('td', { textContent: row.limit });
      const res = el('td', {
        textContent: row.pass === null ? '' : row.pass ? 'Pass' : 'Fail',
        className: row.pass === null ? '' : row.pass ? 'pass' : 'fail',
      });
      if (row.criterion) {
        lim.title = row.criterion;
        res.title = row.criterion;
      }
      tr.append(lim, res);
      body.append(tr);
    }
    table.append(body);
    summary.textContent = `${imoSummary(r.metrics.imo)} Ship: L ${r.lengthM} m; same code as npm run trial.`;
    resultsBox.hidden = false;
  }

  fitButton.addEventListener('click', () => {
    const rec = controller.ownRecord();
    if (!rec) {
      notify('Start a run (or a trial) first: the fit needs a recorded run of your ship.', 'error');
      return;
    }
    try {
      lastFit = fitRecord(rec.track, rec.lengthM);
    } catch (e) {
      notify(`The fit could not be made: ${(e as Error).message.replace(/^identify: /, '')}`, 'error');
      return;
    }
    renderFit(lastFit, rec.modelType, rec.truncated);
  });

  function renderFit(f: KtFitOutcome, modelType: string, truncated: boolean): void {
    const k = f.fit;
    fitTable.replaceChildren();
    fitTable.append(el('caption', { textContent: 'K-T fit' }));
    const rows: [string, string][] = [
      [
        'Recorded run',
        `${modelType === 'mmg' ? 'MMG' : 'Nomoto'} own ship, ${f.durationS.toFixed(1)} s, ${k.samples} samples${truncated ? ' (first 2 h only)' : ''}`,
      ],
      ['K (1/s)', k.kPerS.toPrecision(5)],
      ['T (s)', k.tS.toFixed(2)],
      ['K′', k.kPrime.toFixed(4)],
      ['T′', k.tPrime.toFixed(4)],
      ['U, L used', `${mpsToKn(f.speedMps).toFixed(2)} kn, ${f.lengthM} m`],
      ['Rudder bias δ0 (°)', k.biasFitted ? k.rudderBiasDeg.toFixed(3) : '0 (held: rudder on one side only)'],
      ['RMS heading error (°)', k.rmsHeadingErrorDeg === null ? '—' : k.rmsHeadingErrorDeg.toPrecision(3)],
      ['Max heading error (°)', k.maxHeadingErrorDeg === null ? '—' : k.maxHeadingErrorDeg.toPrecision(3)],
      [
        'RMS rate-of-turn error (°/s)',
        k.rmsRotErrorDegPerS === null ? '—' : k.rmsRotErrorDegPerS.toPrecision(3),
      ],
      ['Max track difference (m)', f.maxTrackErrorM.toFixed(1)],
      ...k.warnings.map((w): [string, string] => ['Caution', w]),
    ];
    const body = el('tbody');
    for (const [q, v] of rows)
      body.append(el('tr', {}, el('th', { scope: 'row', textContent: q }), el('td', { textContent: v })));
    fitTable.append(body);
    fitPlot.replaceChildren(plot(f));
    fitBox.hidden = false;
  }

  return { lastResult: () => last, lastFit: () => lastFit };
}
