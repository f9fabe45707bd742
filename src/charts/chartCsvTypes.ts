/** What the charts hand their CSV export (charts/chartCsv.ts): pure types, no DOM. */
import type { SeriesStore } from './ringBuffer';

export type ChartKind = 'heading' | 'rot';

/** One charted ship's samples, as the CSV export reads them. */
export interface CsvShip {
  readonly index: number;
  readonly name: string;
  readonly store: SeriesStore;
}

export interface ChartCsvOptions {
  readonly span: 'window' | 'full';
  /** Heading chart only: the unwrapped heading instead of [0, 360). */
  readonly unwrapped?: boolean;
}
