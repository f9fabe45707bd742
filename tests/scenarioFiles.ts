/**
 * Scenario-file objects (the JSON form `validateScenario` reads) shared by the unit tests, the
 * end-to-end tests and the benches. Pure data: no test runner is imported here, so bench/ can use it.
 */

/**
 * The seed paper's VLCC as a file's ship (K′ 1.4, T′ 2.9, 320 m × 58 m, 15.5 kn, rudder 1.76 °/s,
 * 35° max), named "Own ship", off Chittagong heading north, no rudder commands; `over` replaces
 * whole fields (e.g. `start`, `rudderCommands`) or adds some (`engineCommands`, `autopilot`).
 */
export function vlccFileShip(over: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    name: 'Own ship',
    model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
    lengthM: 320,
    breadthM: 58,
    speedKn: 15.5,
    rudder: { rateDegPerS: 1.76, maxDeg: 35 },
    start: { latDeg: 22.2, lngDeg: 91.8, headingDeg: 0 },
    rudderCommands: [],
    ...over,
  };
}

/**
 * `hours` of one driven VLCC: a rudder command every 20 simulated minutes (15° starboard, then
 * 10° port, …, the first at 7.5 s), ending at `hours` h.
 */
export function drivenVlccFile(hours: number, name: string) {
  return {
    version: 1,
    name,
    dtS: 0.05,
    durationS: hours * 3600,
    ships: [
      vlccFileShip({
        name: 'VLCC',
        rudderCommands: Array.from({ length: hours * 3 }, (_, k) => ({
          atS: k * 1200 + 7.5,
          deg: k % 2 ? -10 : 15,
        })),
      }),
    ],
  };
}

/**
 * An own ship (the VLCC, heading east off Singapore; `own` adds or replaces its fields) and
 * `count` generated traffic ships (seed 1), each on a route pilot along a lane to the east;
 * `avoidance` is the traffic's (default "none": ships on steady routes, whose pilots give no
 * rudder commands).
 */
export function trafficFleetFile(
  count: number,
  own: Record<string, unknown> = {},
  avoidance: unknown = 'none',
) {
  return {
    version: 1,
    name: 'traffic',
    dtS: 0.05,
    ships: [vlccFileShip({ start: { latDeg: 1.5, lngDeg: 104.4, headingDeg: 90 }, ...own })],
    traffic: {
      seed: 1,
      count,
      lane: { from: { latDeg: 1.5, lngDeg: 104.5 }, to: { latDeg: 1.9, lngDeg: 106 }, widthM: 30000 },
      speedKn: { min: 8, max: 16 },
      lengthM: { min: 80, max: 300 },
      avoidance,
    },
  };
}
