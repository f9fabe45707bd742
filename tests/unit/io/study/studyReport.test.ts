/** report.html: one self-contained page with the heat map, the rates with intervals, the runs, the study file. */
import { describe, expect, it } from 'vitest';
import { studyReportHtml } from '../../../../src/io/study/studyReport';

const summary = {
  name: 'A <test> study',
  nearMissM: [926],
  variants: [
    {
      name: 'today',
      perRun: { nearMiss: [{ distanceM: 926, per1000ShipHours: { mean: 10, low: 6, high: 14 } }] },
    },
    {
      name: 'more',
      perRun: { nearMiss: [{ distanceM: 926, per1000ShipHours: { mean: 20, low: null, high: null } }] },
    },
  ],
};
const cell = (variant: string, w: number, s: number, nm: number) => ({
  type: 'Feature',
  geometry: {
    type: 'Polygon',
    coordinates: [
      [
        [w, s],
        [w + 0.01, s],
        [w + 0.01, s + 0.01],
        [w, s + 0.01],
        [w, s],
      ],
    ],
  },
  properties: { variant, near_misses: nm },
});
const density = {
  type: 'FeatureCollection',
  features: [
    cell('today', 109, 6, 3),
    cell('today', 109.01, 6, 0),
    cell('today', 109.02, 6, 1),
    cell('more', 109, 6, 9),
  ],
};
// a square island in the middle of the cells, and one far away
const island = [
  [
    [109.012, 6.002],
    [109.018, 6.002],
    [109.018, 6.008],
    [109.012, 6.008],
    [109.012, 6.002],
  ],
] as [number, number][][];
const faraway = [
  [
    [10, 50],
    [11, 50],
    [11, 51],
    [10, 50],
  ],
] as [number, number][][];

const html = studyReportHtml({
  studyText: '{ "name": "A <test> study" }',
  summaryJson: JSON.stringify(summary),
  runsCsv: 'variant,run\ntoday,0\ntoday,1\nmore,0\nmore,1\n',
  densityGeojson: JSON.stringify(density),
  land: [island, faraway],
});

describe('study report', () => {
  it('opens offline: no script, no link, nothing fetched', () => {
    expect(html).not.toMatch(/<script|<link|<img|<iframe|https?:|url\(/i);
    expect(html.startsWith('<!doctype html>')).toBe(true);
  });

  it("heat map of the first variant's near misses over the land in view", () => {
    expect(html.match(/<rect class="cell"/g)?.length).toBe(2); // the cells with near misses, variant today
    expect(html).toContain('<title>3 near misses</title>');
    expect(html).not.toContain('<title>9 near misses</title>');
    const land = /<path d="([^"]*)"/.exec(html)![1];
    expect(land.match(/M/g)?.length).toBe(1); // the island; the far one clipped away
  });

  it('the rates with their intervals, the runs table, the study file (escaped)', () => {
    expect(html.match(/<line class="interval"/g)?.length).toBe(1); // "more" has no interval
    expect(html).toContain('>today</text>');
    expect(html.match(/<tr>/g)?.length).toBe(5);
    expect(html).toContain('<pre>{ &quot;name&quot;: &quot;A &lt;test&gt; study&quot; }</pre>');
    expect(html).toContain('<h1>A &lt;test&gt; study</h1>');
  });
});
