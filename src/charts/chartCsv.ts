/**
 * The charts' data as CSV (pure: no DOM), one row per ship per sample, the columns named with
 * their units:
 * - "Recent window" (full resolution, the samples the chart shows):
 *   heading chart `t_s,ship_index,ship,heading_deg` (or `heading_unwrapped_deg` when the chart is
 *   unwrapped); rate-of-turn chart `t_s,ship_index,ship,rot_deg_per_s,rudder_deg`.
 * - "Full run" (the whole run, kept as min/max buckets of `stride` samples each — exact extremes,
 *   as the chart draws them; a bucket of one sample has min = max = that sample):
 *   heading `t_start_s,t_end_s,ship_index,ship,heading_unwrapped_min_deg,heading_unwrapped_max_deg`
 *   (unwrapped: a bucket through north keeps its true extent); rate of turn
 *   `t_start_s,t_end_s,ship_index,ship,rot_min_deg_per_s,rot_max_deg_per_s,rudder_min_deg,rudder_max_deg`.
 * Rows are in ship order, then time. Numbers are written with up to 6 decimals (t with 3); ship
 * names go through csvTextCell (quoted, and never read as a spreadsheet formula).
 */
import type { ChartCsvOptions, ChartKind, CsvShip } from './chartCsvTypes';
import { COL_HEADING_DEG, COL_ROT_DEG_PER_S, COL_RUDDER_DEG } from './shipSeries';
import { csvTextCell } from '../io/trackCsv';

const num = (x: number, digits = 6): string => (Number.isFinite(x) ? String(Number(x.toFixed(digits))) : '');
const wrap360 = (deg: number): number => ((deg % 360) + 360) % 360;

export function chartCsvHeader(kind: ChartKind, o: ChartCsvOptions): string {
  if (o.span === 'window')
    return kind === 'heading'
      ? `t_s,ship_index,ship,${o.unwrapped ? 'heading_unwrapped_deg' : 'heading_deg'}`
      : 't_s,ship_index,ship,rot_deg_per_s,rudder_deg';
  return kind === 'heading'
    ? 't_start_s,t_end_s,ship_index,ship,heading_unwrapped_min_deg,heading_unwrapped_max_deg'
    : 't_start_s,t_end_s,ship_index,ship,rot_min_deg_per_s,rot_max_deg_per_s,rudder_min_deg,rudder_max_deg';
}

export function chartCsv(kind: ChartKind, ships: readonly CsvShip[], o: ChartCsvOptions): string {
  const lines = [chartCsvHeader(kind, o)];
  for (const { index, name, store } of ships) {
    const who = `${index},${csvTextCell(name)}`;
    if (o.span === 'window') {
      for (let i = 0; i < store.windowLength; i++) {
        const t = num(store.windowT(i), 3);
        if (kind === 'heading') {
          const h = store.windowValue(COL_HEADING_DEG, i);
          lines.push(`${t},${who},${num(o.unwrapped ? h : wrap360(h))}`);
        } else
          lines.push(
            `${t},${who},${num(store.windowValue(COL_ROT_DEG_PER_S, i))},${num(store.windowValue(COL_RUDDER_DEG, i))}`,
          );
      }
    } else {
      for (let i = 0; i < store.historyLength; i++) {
        const span = `${num(store.bucketStartT(i), 3)},${num(store.bucketEndT(i), 3)},${who}`;
        const mm = (c: number) => `${num(store.bucketMin(c, i))},${num(store.bucketMax(c, i))}`;
        lines.push(
          kind === 'heading'
            ? `${span},${mm(COL_HEADING_DEG)}`
            : `${span},${mm(COL_ROT_DEG_PER_S)},${mm(COL_RUDDER_DEG)}`,
        );
      }
    }
  }
  return lines.join('\n') + '\n';
}
