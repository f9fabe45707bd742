/** Tiny DOM helpers for the Controls panel: build elements, and write text only when it changes. */

type Attrs = Record<string, string | number | boolean | undefined>;

export function h<K extends keyof HTMLElementTagNameMap>(
  doc: Document,
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = doc.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'text') el.textContent = String(v);
    else if (k === 'class') el.className = String(v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) el.append(c);
  return el;
}

/** Sets textContent if different (per-frame readouts without needless layout work). */
export function setText(el: Element, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

export function fmtDeg(deg: number): string {
  const v = Math.abs(deg) < 0.05 ? 0 : deg;
  return v.toFixed(1);
}

export function fmtRaw(x: number): string {
  return Number.isFinite(x) ? x.toFixed(3) : '—';
}

/**
 * A panel button (`type="button"`, optional tooltip) that gives the focus back after a mouse or
 * touch press, so the arrow keys and W/S steer the ship again rather than stay on the button.
 * Keyboard users keep the focus where they put it (only a pointer release blurs).
 */
export function button(label: string, title?: string, doc: Document = document): HTMLButtonElement {
  const b = doc.createElement('button');
  b.type = 'button';
  b.textContent = label;
  if (title !== undefined) b.title = title;
  b.addEventListener('pointerup', () => doc.defaultView?.setTimeout(() => b.blur(), 0));
  return b;
}
