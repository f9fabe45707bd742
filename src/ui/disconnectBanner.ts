/** A banner (role="alert") across the top of the page, e.g. "… disconnected — rudder held at 12.0°". */
import { h } from './controls/controlsDom';

export interface Banner {
  readonly element: HTMLElement;
  show(text: string): void;
  hide(): void;
  destroy(): void;
}

export function createBanner(doc: Document): Banner {
  const text = h(doc, 'span', { class: 'mts-banner-text' });
  const dismiss = h(doc, 'button', { type: 'button', text: 'Dismiss', class: 'mts-banner-dismiss' });
  const el = h(doc, 'div', { class: 'mts-banner', role: 'alert', hidden: true }, text, dismiss);
  dismiss.addEventListener('click', () => (el.hidden = true));
  doc.body.prepend(el);
  return {
    element: el,
    show(t: string) {
      text.textContent = t;
      el.hidden = false;
    },
    hide() {
      el.hidden = true;
    },
    destroy() {
      el.remove();
    },
  };
}
