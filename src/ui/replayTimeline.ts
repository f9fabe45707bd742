/**
 * The Replay panel: "Replay run" opens a replay of the run so far (or of the loaded file); then
 * Play/Pause, a speed, a timeline scrubber ("Replay time") that jumps to any time, the time shown
 * as "t = … s of … s", how far the timeline is indexed, and "Close replay" (the ship sails on from
 * where the replay is, under your command). The panel only calls its handlers and shows what it is
 * given; src/app/replay/replay.ts decides.
 */
import { TIME_SCALES } from '../app/run/loop';
import type { ReplayHandlers, ReplayView } from '../app/replay/replay';
import { button } from './controls/controlsDom';

export interface ReplayTimeline {
  update(v: ReplayView): void;
}

export function mountReplayTimeline(container: HTMLElement, h: ReplayHandlers): ReplayTimeline {
  const root = document.createElement('section');
  root.className = 'replay-panel';
  root.setAttribute('aria-labelledby', 'replay-title');
  const title = document.createElement('h2');
  title.id = 'replay-title';
  title.textContent = 'Replay';
  const openBtn = button('Replay run', 'Replay the run so far (or the loaded scenario file) on a timeline');
  const play = button('Play', 'Play or pause the replay');
  const speed = document.createElement('select');
  speed.setAttribute('aria-label', 'Replay speed');
  for (const s of TIME_SCALES) {
    const o = document.createElement('option');
    o.value = String(s);
    o.textContent = `×${s}`;
    speed.append(o);
  }
  const scrub = document.createElement('input');
  scrub.type = 'range';
  scrub.min = '0';
  scrub.step = 'any';
  scrub.setAttribute('aria-label', 'Replay time');
  const time = document.createElement('p');
  time.id = 'replay-time';
  time.setAttribute('role', 'status');
  const indexing = document.createElement('p');
  indexing.id = 'replay-indexed';
  const close = button('Close replay', 'End the replay: the ship sails on from here under your command');
  const row1 = document.createElement('div');
  row1.className = 'mts-row';
  row1.append(openBtn, play, speed, close);
  const row2 = document.createElement('div');
  row2.className = 'mts-row';
  row2.append(scrub);
  scrub.style.flex = '1';
  root.append(title, row1, row2, time, indexing);
  container.append(root);

  // While the scrubber is held, the replay's time does not move it under the pointer.
  let dragging = false;
  let pending: number | null = null;
  scrub.addEventListener('pointerdown', () => (dragging = true));
  window.addEventListener('pointerup', () => (dragging = false));
  scrub.addEventListener('input', () => {
    // One jump per frame however fast the scrubber moves.
    if (pending === null)
      pending = window.requestAnimationFrame(() => {
        pending = null;
        h.seek(Number(scrub.value));
      });
  });
  openBtn.addEventListener('click', () => h.open());
  play.addEventListener('click', () => h.playPause());
  speed.addEventListener('change', () => h.speed(Number(speed.value)));
  close.addEventListener('click', () => h.close());

  let last = '';
  const update = (v: ReplayView) => {
    const key = JSON.stringify(v);
    if (key === last) return;
    last = key;
    openBtn.hidden = v.open;
    for (const el of [play, speed, close, row2, time, indexing]) el.hidden = !v.open;
    if (!v.open) return;
    play.textContent = v.playing ? 'Pause' : 'Play';
    speed.value = String(v.scale);
    scrub.max = String(v.endS);
    if (!dragging && pending === null) scrub.value = String(v.tS);
    time.textContent = `t = ${v.tS.toFixed(1)} s of ${v.endS.toFixed(1)} s`;
    indexing.textContent =
      v.indexed >= 1
        ? 'Timeline ready: jumps re-simulate from the nearest checkpoint.'
        : `Indexing the timeline: ${Math.floor(v.indexed * 100)} %`;
  };
  update({ open: false, tS: 0, endS: 0, playing: false, scale: 1, indexed: 0 });
  return { update };
}
