import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chartCsv } from '../../../src/charts/chartCsv';
import { csvTextCell } from '../../../src/io/trackCsv';
import { ShipSeries } from '../../../src/charts/shipSeries';
import { chartShip as ship } from '../helpers';

/** A parsed CSV (no quoted commas in these tests except where said). */
const rows = (csv: string) =>
  csv
    .trim()
    .split('\n')
    .map((l) => l.split(','));

describe('chart CSV', () => {
  it('Recent window: the exact samples, heading in [0, 360) unless unwrapped, named columns', () => {
    const s = new ShipSeries(3, 'Own ship', { windowCapacity: 100, historyCapacity: 16 });
    // A turn to port through north: 10°, 5°, 0°, 355°, 350°.
    [10, 5, 0, 355, 350].forEach((h, i) => s.record(ship(i * 0.5, h, -0.1 * i, -20)));
    const ships = [{ index: 3, name: 'Own ship', store: s.store }];
    const wrapped = rows(chartCsv('heading', ships, { span: 'window' }));
    expect(wrapped[0]).toEqual(['t_s', 'ship_index', 'ship', 'heading_deg']);
    expect(wrapped.slice(1)).toEqual([
      ['0', '3', 'Own ship', '10'],
      ['0.5', '3', 'Own ship', '5'],
      ['1', '3', 'Own ship', '0'],
      ['1.5', '3', 'Own ship', '355'],
      ['2', '3', 'Own ship', '350'],
    ]);
    const unwrapped = rows(chartCsv('heading', ships, { span: 'window', unwrapped: true }));
    expect(unwrapped[0][3]).toBe('heading_unwrapped_deg');
    expect(unwrapped.slice(1).map((r) => r[3])).toEqual(['10', '5', '0', '-5', '-10']);
    const rot = rows(chartCsv('rot', ships, { span: 'window' }));
    expect(rot[0]).toEqual(['t_s', 'ship_index', 'ship', 'rot_deg_per_s', 'rudder_deg']);
    expect(rot[5]).toEqual(['2', '3', 'Own ship', '-0.4', '-20']);
  });

  it('names with commas or quotes are quoted (RFC 4180), and never read as a formula', () => {
    expect(csvTextCell('Tug "Ajax", 2')).toBe('"Tug ""Ajax"", 2"');
    const f = new ShipSeries(0, '=HYPERLINK("x")', { windowCapacity: 4, historyCapacity: 2 });
    f.record(ship(0, 1));
    expect(
      chartCsv('heading', [{ index: 0, name: '=HYPERLINK("x")', store: f.store }], { span: 'window' }),
    ).toBe('t_s,ship_index,ship,heading_deg\n0,0,"\'=HYPERLINK(""x"")",1\n');
    const s = new ShipSeries(0, 'a,b', { windowCapacity: 4, historyCapacity: 2 });
    s.record(ship(0, 1));
    expect(chartCsv('heading', [{ index: 0, name: 'a,b', store: s.store }], { span: 'window' })).toBe(
      't_s,ship_index,ship,heading_deg\n0,0,"a,b",1\n',
    );
  });

  it('Full run: each bucket row holds the exact min and max of the samples in its time span', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: -5, max: 5, noNaN: true }),
            fc.double({ min: -35, max: 35, noNaN: true }),
          ),
          {
            minLength: 1,
            maxLength: 300,
          },
        ),
        (samples) => {
          const s = new ShipSeries(1, 'T', { windowCapacity: 8, historyCapacity: 8 });
          samples.forEach(([rot, rudder], i) => s.record(ship(i, (i * 7) % 360, rot, rudder)));
          const r = rows(chartCsv('rot', [{ index: 1, name: 'T', store: s.store }], { span: 'full' }));
          expect(r[0]).toEqual([
            't_start_s',
            't_end_s',
            'ship_index',
            'ship',
            'rot_min_deg_per_s',
            'rot_max_deg_per_s',
            'rudder_min_deg',
            'rudder_max_deg',
          ]);
          let covered = 0;
          for (const row of r.slice(1)) {
            const [t0, t1] = [Number(row[0]), Number(row[1])];
            const inside = samples.filter((_, i) => i >= t0 && i <= t1);
            covered += inside.length;
            const round = (x: number) => Number(x.toFixed(6)) + 0; // -0 is written "0"
            expect(Number(row[4])).toBe(round(Math.min(...inside.map((x) => x[0]))));
            expect(Number(row[5])).toBe(round(Math.max(...inside.map((x) => x[0]))));
            expect(Number(row[6])).toBe(round(Math.min(...inside.map((x) => x[1]))));
            expect(Number(row[7])).toBe(round(Math.max(...inside.map((x) => x[1]))));
          }
          expect(covered).toBe(samples.length); // every sample in exactly one bucket
        },
      ),
      { numRuns: 150 },
    );
  });
});
