/**
 * Writes examples/imazu/: Imazu's 22 encounter situations (tests/unit/sim/avoidance/imazu.ts, as
 * set up by Sawada et al. 2021: KVLCC2 ships, every ship at one point 25 min after the start, the
 * overtaken ships slow) as scenario files, in two variants: `-own` (only the own ship keeps a
 * lookout, the targets hold their courses) and `-all` (every ship keeps one). Every ship is on a
 * route through the meeting point to a waypoint 25 min beyond it, so "back on her route" can be
 * measured. The meeting point is open sea (South China Sea, 6° N 109° E). Rerun after changing
 * the set-up: `npx tsx scripts/imazu-examples.ts`.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { offsetRad } from '../src/geo/spherical';
import { degToRad, knToMps, radToDeg } from '../src/units/units';
import { IMAZU_CASES, IMAZU_MEET_S, type ImazuCase } from '../tests/unit/sim/avoidance/imazu';

export const IMAZU_DIR = 'examples/imazu';
const MEET = { latDeg: 6, lngDeg: 109 };
const SPEED_KN = 15.5;
const SLOW_KN = 6;

function at(distanceM: number, courseDeg: number): { latDeg: number; lngDeg: number } {
  const o = new Float64Array(2);
  const c = degToRad(courseDeg);
  offsetRad(degToRad(MEET.latDeg), degToRad(MEET.lngDeg), distanceM, Math.cos(c), Math.sin(c), o);
  const r = (x: number) => Number(radToDeg(x).toFixed(9));
  return { latDeg: r(o[0]), lngDeg: r(o[1]) };
}

function ship(name: string, headingDeg: number, speedKn: number, avoid: boolean, own: boolean) {
  const run = knToMps(speedKn) * IMAZU_MEET_S;
  return {
    name,
    ...(own ? {} : { role: 'traffic' }),
    model: { type: 'mmg', preset: 'KVLCC2' },
    lengthM: 320,
    breadthM: 58,
    speedKn,
    rudder: { rateDegPerS: 1.76, maxDeg: 35 },
    start: { ...at(run, headingDeg + 180), headingDeg },
    rudderCommands: [],
    autopilot: { mode: 'route', waypoints: [at(run, headingDeg)] },
    avoidance: avoid ? { rules: 'colreg' } : 'none',
  };
}

export function imazuScenario(c: ImazuCase, every: boolean) {
  return {
    version: 1,
    name: `Imazu case ${c.n} (${c.situations.join(', ')}): ${every ? 'every ship keeps a lookout' : 'only the own ship keeps a lookout'}`,
    dtS: 0.1,
    durationS: 2 * IMAZU_MEET_S,
    encounters: { cpaAlarmM: 1852, tcpaAlarmS: 720 },
    ships: [
      ship('Own', 0, SPEED_KN, true, true),
      ...c.headingsDeg.map((h, k) =>
        ship(`T${k + 1}`, h, k === 0 && c.slowFirst ? SLOW_KN : SPEED_KN, every, false),
      ),
    ],
  };
}

export const imazuFile = (n: number, every: boolean) =>
  `${IMAZU_DIR}/imazu-${String(n).padStart(2, '0')}-${every ? 'all' : 'own'}.json`;

if (process.argv[1]?.endsWith('imazu-examples.ts')) {
  mkdirSync(IMAZU_DIR, { recursive: true });
  for (const c of IMAZU_CASES)
    for (const every of [false, true])
      writeFileSync(imazuFile(c.n, every), JSON.stringify(imazuScenario(c, every), null, 2) + '\n');
  console.log(`wrote ${IMAZU_CASES.length * 2} files to ${IMAZU_DIR}/`);
}
