/**
 * The steering controller's live raw axes in the Controls panel: one bar (role "meter", −1…+1)
 * with its number per axis, the mapped rudder axis highlighted. Updated once per frame.
 */
import { fmtRaw, h, setText } from './controlsDom';

export class PadAxisMeters {
  readonly element: HTMLElement;
  private rows: { bar: HTMLElement; fill: HTMLElement; num: HTMLElement; row: HTMLElement }[] = [];

  constructor(private readonly doc: Document) {
    this.element = h(doc, 'div', { class: 'mts-axes', role: 'group', 'aria-label': 'Raw axis values' });
  }

  /** One meter per axis of a newly seen controller. */
  rebuild(axes: readonly number[]): void {
    this.element.replaceChildren();
    this.rows = axes.map((_, i) => {
      const fill = h(this.doc, 'span', { class: 'mts-bar-fill' });
      const bar = h(
        this.doc,
        'span',
        {
          class: 'mts-bar',
          role: 'meter',
          'aria-label': `Axis ${i}`,
          'aria-valuemin': -1,
          'aria-valuemax': 1,
        },
        fill,
      );
      const num = h(this.doc, 'span', { class: 'mts-bar-num', 'data-axis': i });
      const row = h(
        this.doc,
        'div',
        { class: 'mts-axis' },
        h(this.doc, 'span', { text: `Axis ${i}` }),
        bar,
        num,
      );
      this.element.append(row);
      return { bar, fill, num, row };
    });
  }

  /** The current raw values; `rudderAxis` (or null) is highlighted. */
  show(axes: readonly number[], rudderAxis: number | null): void {
    axes.forEach((x, i) => {
      const r = this.rows[i];
      if (!r) return;
      const v = Math.max(-1, Math.min(1, Number.isFinite(x) ? x : 0));
      const left = v < 0 ? 50 + v * 50 : 50;
      r.fill.style.left = `${left}%`;
      r.fill.style.width = `${Math.abs(v) * 50}%`;
      r.bar.setAttribute('aria-valuenow', fmtRaw(x));
      setText(r.num, fmtRaw(x));
      r.row.classList.toggle('mts-axis-rudder', rudderAxis === i);
    });
  }
}
