import { validateScenario, type Scenario } from '../../../../src/io/scenario';
import { vlccFileShip } from '../../../scenarioFiles';

/** The seed paper's Nomoto VLCC off Singapore heading 080° (a file's ship; give it its commands). */
export const NOMOTO_SHIP = vlccFileShip({
  name: 'Nomoto',
  start: { latDeg: 1.2, lngDeg: 103.7, headingDeg: 80 },
});

/** An MMG KVLCC2 0.01° north of NOMOTO_SHIP, heading north (a file's ship, without commands). */
export const KVLCC2_SHIP = {
  name: 'KVLCC2',
  model: { type: 'mmg', preset: 'KVLCC2' },
  lengthM: 320,
  breadthM: 58,
  speedKn: 15.5,
  rudder: { rateDegPerS: 2.32, maxDeg: 35 },
  start: { latDeg: 1.21, lngDeg: 103.7, headingDeg: 0 },
};

/** A gusting 20 kn wind from 250° and a 1 kn current setting 045°. */
export const WIND_AND_CURRENT = {
  wind: { fromDeg: 250, speedKn: 20, gustKn: 6, seed: 3 },
  current: { setDeg: 45, driftKn: 1 },
};

/** Two ships in wind and current, turning both ways, an engine order; `own`: which one is ship 0. */
export function recordingScenario(own: 0 | 1 = 0): Scenario {
  const ships = [
    {
      ...NOMOTO_SHIP,
      rudderCommands: [
        { atS: 0, deg: 20 },
        { atS: 137.3, deg: -15 },
        { atS: 410, deg: 35 },
      ],
      engineCommands: [{ atS: 300, order: 'slow_ahead' }],
    },
    {
      ...KVLCC2_SHIP,
      rudderCommands: [
        { atS: 5, deg: -35 },
        { atS: 250, deg: 10 },
      ],
      engineCommands: [{ atS: 200, order: 'half_ahead' }],
    },
  ];
  return validateScenario({
    version: 1,
    name: 'recording',
    dtS: 0.05,
    environment: WIND_AND_CURRENT,
    ships: own === 0 ? ships : [ships[1], ships[0]],
  });
}
