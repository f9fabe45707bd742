/** Tracks from a real World run shared by the export tests: the crossing, both ships turning. */
import { readFileSync } from 'node:fs';
import { buildWorld, loadScenario } from '../../../../src/io/scenario';
import { TrackRecorder, type ShipTrack } from '../../../../src/io/export/tracks';
import { degToRad } from '../../../../src/units/units';

export const START_UTC_MS = Date.UTC(2025, 6, 14, 9, 30, 0);

export function crossingTracks(durationS = 600, everyS = 10): ShipTrack[] {
  const world = buildWorld(loadScenario(readFileSync('examples/encounter-crossing.json', 'utf8')));
  world.setRudderCommand(0, degToRad(15));
  world.setRudderCommand(1, degToRad(-10));
  const rec = new TrackRecorder();
  const stepsPerSample = Math.round(everyS / 0.05);
  const samples = Math.round(durationS / everyS);
  for (let k = 0; k <= samples; k++) {
    rec.add(world.snapshot());
    if (k < samples) world.steps(stepsPerSample);
  }
  return rec.tracks();
}

/** A straight eastbound track across the antimeridian at 1 point per minute. */
export function antimeridianTrack(): ShipTrack {
  const points = [179.9, 179.95, -179.99, -179.95].map((lngDeg, i) => ({
    tS: i * 60,
    latDeg: -16.5,
    lngDeg,
    headingDeg: 90,
    courseDeg: 90,
    speedKn: 10,
    sogKn: 10,
    cogDeg: 90,
  }));
  return { index: 0, name: 'Fiji & <Co>', role: 'own', lengthM: 100, breadthM: 16, points };
}
