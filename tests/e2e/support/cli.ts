/** The CLI (`npm run simulate`) as the e2e tests' reference for what the page computes. */
import { execFileSync } from 'node:child_process';

/**
 * Ship `ship`'s track CSV row at `tS` from the CLI on `file`, with a row every step (0.05 s), run
 * on to just past `tS`; throws if there is none.
 */
export function cliRowAt(file: string, tS: number, ship = 'Own ship'): string[] {
  const csv = execFileSync(
    'npx',
    ['tsx', 'src/cli/simulate.ts', file, '--every', '0.05', '--duration', String(Math.ceil(tS) + 1)],
    { encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 },
  );
  const row = csv
    .trim()
    .split('\n')
    .slice(1)
    .map((l) => l.split(','))
    .find((r) => r[1] === ship && Math.abs(Number(r[0]) - tS) < 1e-6);
  if (!row) throw new Error(`no CLI row at t = ${tS}`);
  return row;
}
