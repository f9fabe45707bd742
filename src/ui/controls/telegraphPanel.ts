/**
 * The "Engine telegraph" panel: one button per order (Full/Half/Slow/Dead Slow Ahead, Stop, and
 * the astern orders, off with the reason for a ship without astern), the order in force pressed
 * (aria-pressed) and named, and the propeller revolutions of an MMG ship. The panel only calls
 * `order` and shows the view it is given (app/run/telegraph.ts): the order goes through the one
 * engine path, and W/S on the keyboard or a throttle axis move the same telegraph.
 */
import { ASTERN_REFUSED, isAsternOrder, type EngineOrder } from '../../sim/models/engine';
import { ENGINE_ORDER_LABELS, TELEGRAPH_NOTCHES, type TelegraphView } from '../../app/run/telegraph';
import { button } from './controlsDom';
import './telegraph.css';

export interface TelegraphPanel {
  show(v: TelegraphView): void;
}

export function mountTelegraphPanel(container: HTMLElement, order: (o: EngineOrder) => void): TelegraphPanel {
  const root = document.createElement('section');
  root.className = 'telegraph-panel';
  root.setAttribute('aria-labelledby', 'telegraph-title');
  const title = document.createElement('h2');
  title.id = 'telegraph-title';
  title.textContent = 'Engine telegraph';
  const group = document.createElement('div');
  group.className = 'telegraph-orders';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', 'Engine orders');
  const buttons = new Map<EngineOrder, HTMLButtonElement>();
  // Ahead at the top, as on a bridge telegraph.
  for (const o of [...TELEGRAPH_NOTCHES].reverse()) {
    const b = button(ENGINE_ORDER_LABELS[o]);
    b.dataset.order = o;
    b.className = isAsternOrder(o) ? 'astern' : o === 'stop' ? 'stop' : 'ahead';
    b.setAttribute('aria-pressed', 'false');
    b.addEventListener('click', () => order(o));
    buttons.set(o, b);
    group.append(b);
  }
  const status = document.createElement('p');
  status.id = 'telegraph-status';
  status.setAttribute('role', 'status');
  const keys = document.createElement('p');
  keys.className = 'telegraph-note';
  keys.textContent =
    'Keys: W one notch ahead, S one notch astern. A throttle axis can be mapped under Controls.';
  root.append(title, group, status, keys);
  container.append(root);

  let shown = '';
  return {
    show(v) {
      for (const [o, b] of buttons) {
        const pressed = String(o === v.order);
        if (b.getAttribute('aria-pressed') !== pressed) b.setAttribute('aria-pressed', pressed);
        const off = isAsternOrder(o) && !v.asternAvailable;
        if (b.disabled !== off) {
          b.disabled = off;
          b.title = off ? `Not for this ship: ${ASTERN_REFUSED}.` : '';
        }
      }
      const text =
        `Ordered: ${ENGINE_ORDER_LABELS[v.order]}` +
        (v.revPerMin === null ? '' : ` · propeller ${v.revPerMin.toFixed(1)} rev/min`);
      if (text !== shown) status.textContent = shown = text;
    },
  };
}
