/** The toolbar: Start, Pause/Resume, Reset, time acceleration, follow ship, files. Labels are a contract. */
import { TIME_SCALES } from '../app/run/loop';
import type { RunState } from '../app/run/controller';

export interface ToolbarHandlers {
  start(): void;
  pauseResume(): void;
  reset(): void;
  timeScale(scale: number): void;
  follow(on: boolean): void;
  addShip(): void;
  exportCsv(): void;
  saveScenario(): void;
  loadScenario(file: File): void;
}

export interface Toolbar {
  /**
   * `whyNot`: why the form cannot start (the field and what is wrong); Start's tooltip says it
   * while Start is disabled for it.
   */
  setState(state: RunState, canStart: boolean, whyNot?: string | null): void;
  setTimeScale(scale: number): void;
  setFollow(on: boolean): void;
}

function button(label: string, onClick: () => void, title = ''): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = label;
  if (title) b.title = title;
  b.addEventListener('click', onClick);
  return b;
}

/**
 * After a mouse or touch change, give the focus back to the page so the arrow keys and Space steer
 * again (a focused select would take the arrows, a focused checkbox the Space). Keyboard users who
 * Tab to a control keep their focus.
 */
function releaseFocusAfterPointer(el: HTMLElement): void {
  let byPointer = false;
  el.addEventListener('pointerdown', () => (byPointer = true));
  el.addEventListener('keydown', () => (byPointer = false));
  el.addEventListener('change', () => {
    if (byPointer) el.blur();
    byPointer = false;
  });
}

export function mountToolbar(container: HTMLElement, h: ToolbarHandlers): Toolbar {
  const START_TIP = 'Start the ship from the given position';
  const start = button('Start', h.start, START_TIP);
  start.className = 'primary';
  const pause = button('Pause', h.pauseResume, 'Pause or resume (Space)');
  const reset = button('Reset', h.reset, 'Stop and clear the run');

  const scaleLabel = document.createElement('label');
  scaleLabel.textContent = 'Time acceleration ';
  const scale = document.createElement('select');
  scale.id = 'time-scale';
  for (const s of TIME_SCALES) {
    const o = document.createElement('option');
    o.value = String(s);
    o.textContent = `×${s}`;
    scale.append(o);
  }
  scale.addEventListener('change', () => h.timeScale(Number(scale.value)));
  releaseFocusAfterPointer(scale);
  scaleLabel.append(scale);

  const followLabel = document.createElement('label');
  followLabel.className = 'inline-check';
  const follow = document.createElement('input');
  follow.type = 'checkbox';
  follow.id = 'follow-ship';
  follow.addEventListener('change', () => h.follow(follow.checked));
  releaseFocusAfterPointer(follow);
  followLabel.append(follow, document.createTextNode(' Follow ship'));

  const add = button(
    'Add ship',
    h.addShip,
    'Add another ship with the form’s values (e.g. another T′) to compare',
  );
  const csv = button(
    'Export track CSV',
    h.exportCsv,
    'Download the track as CSV (t_s, lat_deg, …), one row per second',
  );
  const save = button(
    'Save scenario',
    h.saveScenario,
    'Download the run as a scenario file, with the rudder commands given',
  );
  const loadLabel = document.createElement('label');
  loadLabel.className = 'file-button';
  loadLabel.textContent = 'Load scenario';
  const load = document.createElement('input');
  load.type = 'file';
  load.accept = '.json,application/json';
  load.addEventListener('change', () => {
    const f = load.files?.[0];
    if (f) h.loadScenario(f);
    load.value = '';
  });
  loadLabel.append(load);

  const group1 = document.createElement('div');
  group1.className = 'toolbar-group';
  group1.append(start, pause, reset, scaleLabel, followLabel);
  const group2 = document.createElement('div');
  group2.className = 'toolbar-group';
  group2.append(add, csv, save, loadLabel);
  container.append(group1, group2);

  return {
    setState(state, canStart, whyNot) {
      start.disabled = state !== 'idle' || !canStart;
      start.title =
        state !== 'idle'
          ? 'Start is disabled while a run is going: Reset (or Load scenario) first'
          : !canStart
            ? `Start is disabled: ${whyNot ?? 'some inputs are invalid (see the marked fields)'}`
            : START_TIP;
      pause.disabled = state === 'idle';
      pause.textContent = state === 'paused' ? 'Resume' : 'Pause';
      reset.disabled = state === 'idle';
      csv.disabled = state === 'idle';
      // Ships are queued to start together (a scenario file has no late starts): only before Start.
      add.disabled = state !== 'idle';
      save.disabled = false;
    },
    setTimeScale(s) {
      scale.value = String(s);
    },
    setFollow(on) {
      follow.checked = on;
    },
  };
}
