/**
 * DIR/report.html: one self-contained page (no script, no fetch, no font or tile from outside: it
 * opens offline) with the near-miss heat map of the first variant over the coastline (inline SVG,
 * the land clipped to the study's area), the rate per 1 000 ship-hours of each variant with its
 * 95 % interval as a chart, the runs table and the study file. Pure: strings in, a string out.
 */
import type { PlanarPolygon, Ring } from '../../geo/coastline/antimeridian';

interface Cell {
  readonly variant: string;
  readonly bounds: [number, number, number, number]; // west, south, east, north (deg)
  readonly nearMisses: number;
}

const esc = (s: string) =>
  s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const num = (x: number | null) => (x === null ? '–' : Number(x.toPrecision(4)).toString());

/** Sutherland–Hodgman: a ring clipped to the box (the box's edges close what is cut off). */
function clipRing(ring: Ring, [w, s, e, n]: [number, number, number, number]): Ring {
  const edges: [(p: number[]) => boolean, (a: number[], b: number[]) => [number, number]][] = [
    [(p) => p[0] >= w, (a, b) => [w, a[1] + ((b[1] - a[1]) * (w - a[0])) / (b[0] - a[0])]],
    [(p) => p[0] <= e, (a, b) => [e, a[1] + ((b[1] - a[1]) * (e - a[0])) / (b[0] - a[0])]],
    [(p) => p[1] >= s, (a, b) => [a[0] + ((b[0] - a[0]) * (s - a[1])) / (b[1] - a[1]), s]],
    [(p) => p[1] <= n, (a, b) => [a[0] + ((b[0] - a[0]) * (n - a[1])) / (b[1] - a[1]), n]],
  ];
  let out: Ring = ring;
  for (const [inside, cross] of edges) {
    const input = out;
    out = [];
    for (let k = 0; k < input.length; k++) {
      const cur = input[k];
      const prev = input[(k + input.length - 1) % input.length];
      if (inside(cur)) {
        if (!inside(prev)) out.push(cross(prev, cur));
        out.push(cur);
      } else if (inside(prev)) out.push(cross(prev, cur));
    }
    if (out.length === 0) break;
  }
  return out;
}

function heatMap(cells: readonly Cell[], land: readonly PlanarPolygon[]): string {
  if (cells.length === 0) return '<p>No cells.</p>';
  let [w, s, e, n] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const c of cells) {
    w = Math.min(w, c.bounds[0]);
    s = Math.min(s, c.bounds[1]);
    e = Math.max(e, c.bounds[2]);
    n = Math.max(n, c.bounds[3]);
  }
  const cosLat = Math.cos(((s + n) / 2) * (Math.PI / 180));
  // 10 % around the cells, and at least half as tall as wide (a lane would be a sliver)
  const padLng = 0.1 * (e - w);
  const padLat = Math.max(0.1 * (n - s), (0.5 * (e - w + 2 * padLng) * cosLat - (n - s)) / 2);
  const box: [number, number, number, number] = [w - padLng, s - padLat, e + padLng, n + padLat];
  const width = 800;
  const scale = width / ((box[2] - box[0]) * cosLat);
  const height = Math.max(50, Math.round((box[3] - box[1]) * scale));
  const x = (lng: number) => ((lng - box[0]) * cosLat * scale).toFixed(1);
  const y = (lat: number) => ((box[3] - lat) * scale).toFixed(1);
  const paths: string[] = [];
  for (const poly of land)
    for (const ring of poly) {
      const r = clipRing(ring, box);
      if (r.length >= 3) paths.push('M' + r.map((p) => `${x(p[0])},${y(p[1])}`).join('L') + 'Z');
    }
  const max = Math.max(1, ...cells.map((c) => c.nearMisses));
  const rects = cells
    .filter((c) => c.nearMisses > 0)
    .map((c) => {
      const a = (0.15 + (0.85 * c.nearMisses) / max).toFixed(3);
      const [cw, cs, ce, cn] = c.bounds;
      const rw = (Number(x(ce)) - Number(x(cw))).toFixed(1);
      const rh = (Number(y(cs)) - Number(y(cn))).toFixed(1);
      return `<rect class="cell" x="${x(cw)}" y="${y(cn)}" width="${rw}" height="${rh}" fill="rgb(220,30,30)" fill-opacity="${a}"><title>${c.nearMisses} near misses</title></rect>`;
    });
  return `<svg role="img" aria-label="Near-miss heat map" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}"><rect width="100%" height="100%" fill="#dbe9f6"/><path d="${paths.join('')}" fill="#e8dcc0" stroke="#8a7a55" stroke-width="0.5" fill-rule="evenodd"/>${rects.join('')}</svg>`;
}

interface SummaryVariant {
  name: string;
  perRun: {
    nearMiss: {
      distanceM: number;
      per1000ShipHours: { mean: number; low: number | null; high: number | null };
    }[];
  };
}

function ratesChart(variants: readonly SummaryVariant[], distanceIndex: number): string {
  const rows = variants.map((v) => ({ name: v.name, e: v.perRun.nearMiss[distanceIndex].per1000ShipHours }));
  const max = Math.max(1e-9, ...rows.map((r) => r.e.high ?? r.e.mean));
  const barH = 28;
  const left = 160;
  const w = 600;
  const sx = (v: number) => (left + (Math.max(0, v) / max) * (w - left - 90)).toFixed(1);
  const parts = rows.map((r, k) => {
    const y0 = 10 + k * barH;
    const bar = `<rect x="${left}" y="${y0}" width="${(Number(sx(r.e.mean)) - left).toFixed(1)}" height="${barH - 10}" fill="#4a7fb5"/>`;
    const ci =
      r.e.low === null || r.e.high === null
        ? ''
        : `<line class="interval" x1="${sx(r.e.low)}" x2="${sx(r.e.high)}" y1="${y0 + (barH - 10) / 2}" y2="${y0 + (barH - 10) / 2}" stroke="#111" stroke-width="2"/>`;
    return `<text x="${left - 6}" y="${y0 + 13}" text-anchor="end" font-size="12">${esc(r.name)}</text>${bar}${ci}<text x="${Number(sx(r.e.high ?? r.e.mean)) + 4}" y="${y0 + 13}" font-size="11">${num(r.e.mean)}</text>`;
  });
  return `<svg role="img" aria-label="Near misses per 1 000 ship-hours" viewBox="0 0 ${w} ${20 + rows.length * barH}" width="${w}" height="${20 + rows.length * barH}">${parts.join('')}</svg>`;
}

function table(csv: string): string {
  const [head, ...rows] = csv.trimEnd().split('\n');
  const cells = (l: string, tag: string) =>
    l
      .split(',')
      .map((c) => `<${tag}>${esc(c)}</${tag}>`)
      .join('');
  return `<table><thead><tr>${cells(head, 'th')}</tr></thead><tbody>${rows.map((r) => `<tr>${cells(r, 'td')}</tr>`).join('')}</tbody></table>`;
}

/** The report from the study's own files (their text as written) and the land polygons (deg). */
export function studyReportHtml(parts: {
  studyText: string;
  summaryJson: string;
  runsCsv: string;
  densityGeojson: string;
  land: readonly PlanarPolygon[];
}): string {
  const summary = JSON.parse(parts.summaryJson) as {
    name: string;
    nearMissM: number[];
    variants: SummaryVariant[];
  };
  const density = JSON.parse(parts.densityGeojson) as {
    features: {
      geometry: { coordinates: number[][][] };
      properties: { variant: string; near_misses: number };
    }[];
  };
  const first = summary.variants[0].name;
  const cells: Cell[] = density.features
    .filter((f) => f.properties.variant === first)
    .map((f) => {
      const ring = f.geometry.coordinates[0];
      return {
        variant: first,
        bounds: [ring[0][0], ring[0][1], ring[2][0], ring[2][1]],
        nearMisses: f.properties.near_misses,
      };
    });
  const d = summary.nearMissM[0];
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>${esc(summary.name)}: study report</title>
<style>body{font:14px system-ui,sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}pre{background:#f4f4f4;padding:1em;overflow:auto}</style>
</head><body>
<h1>${esc(summary.name)}</h1>
<section aria-label="Heat map"><h2>Near misses below ${d} m, variant “${esc(first)}”, over all runs</h2>${heatMap(cells, parts.land)}</section>
<section aria-label="Rates"><h2>Near misses below ${d} m per 1 000 ship-hours (mean and 95 % interval over runs)</h2>${ratesChart(summary.variants, 0)}</section>
<section aria-label="Runs"><h2>Runs</h2>${table(parts.runsCsv)}</section>
<section aria-label="Study file"><h2>Study file</h2><pre>${esc(parts.studyText)}</pre></section>
</body></html>
`;
}
