/**
 * The K′/T′ fit's small SVG plots for the Trials panel: heading vs time, and the track (north up,
 * equal scales), the recorded run (solid) under the fitted K-T response (dashed).
 */
import type { KtFitOutcome } from '../../app/trials/ktFit';
import { shipColor } from '../../style/palette';

const SVG = 'http://www.w3.org/2000/svg';

function svgEl(tag: string, attrs: Record<string, string | number>): SVGElement {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

/** Two small plots: heading vs time, and the track (north up, equal scales); recorded vs fitted. */
export function plot(f: KtFitOutcome): SVGElement {
  const W = 340;
  const H = 130;
  const pad = 28;
  const o = f.overlay;
  const svg = svgEl('svg', { viewBox: `0 0 ${W} ${2 * H + 24}`, width: '100%', role: 'img' });
  svg.setAttribute('aria-label', 'Recorded run and fitted K-T response: heading vs time, and the track');
  const recColor = shipColor(0);
  const fitColor = '#d62728';

  function panel(
    y0: number,
    title: string,
    xs: [Float64Array, Float64Array],
    ys: [Float64Array, Float64Array],
    equal: boolean,
  ) {
    let x0 = Infinity,
      x1 = -Infinity,
      yA = Infinity,
      yB = -Infinity;
    for (const a of xs)
      for (const v of a) {
        x0 = Math.min(x0, v);
        x1 = Math.max(x1, v);
      }
    for (const a of ys)
      for (const v of a) {
        yA = Math.min(yA, v);
        yB = Math.max(yB, v);
      }
    if (!(x1 > x0)) x1 = x0 + 1;
    if (!(yB > yA)) yB = yA + 1;
    let sx = (W - 2 * pad) / (x1 - x0);
    let sy = (H - 2 * pad + 12) / (yB - yA);
    if (equal) sx = sy = Math.min(sx, sy);
    const px = (v: number) => pad + (v - x0) * sx;
    const py = (v: number) => y0 + H - pad + 6 - (v - yA) * sy;
    svg.append(
      svgEl('rect', {
        x: pad,
        y: y0 + 14,
        width: W - 2 * pad,
        height: H - 2 * pad + 12,
        fill: 'none',
        stroke: '#d5dbe1',
      }),
    );
    const t = svgEl('text', { x: pad, y: y0 + 10, 'font-size': 10, fill: '#17202a' });
    t.textContent = title;
    svg.append(t);
    [recColor, fitColor].forEach((c, k) => {
      let d = '';
      for (let i = 0; i < xs[k].length; i++)
        d += `${i ? 'L' : 'M'}${px(xs[k][i]).toFixed(1)},${py(ys[k][i]).toFixed(1)}`;
      svg.append(
        svgEl('path', {
          d,
          fill: 'none',
          stroke: c,
          'stroke-width': k ? 1.5 : 3,
          'stroke-dasharray': k ? '5 3' : '',
          opacity: k ? 1 : 0.6,
        }),
      );
    });
  }
  panel(
    0,
    'Heading (°) vs time (s): recorded (solid), K-T fit (dashed)',
    [o.tS, o.tS],
    [o.recordedHeadingDeg, o.fittedHeadingDeg],
    false,
  );
  panel(
    H + 20,
    'Track, north up (m): recorded (solid), K-T fit (dashed)',
    [o.recordedEastM, o.fittedEastM],
    [o.recordedNorthM, o.fittedNorthM],
    true,
  );
  return svg;
}
