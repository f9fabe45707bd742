/** The own ship of the small test studies' scenarios (the CLI's, the file loader's and the outputs' tests). */
export const STUDY_OWN_SHIP = {
  name: 'Own',
  model: { type: 'nomoto', kPrime: 2, tPrime: 2 },
  lengthM: 200,
  breadthM: 32,
  speedKn: 12,
  rudder: { rateDegPerS: 2.5, maxDeg: 35 },
  start: { latDeg: 6.0, lngDeg: 109.03, headingDeg: 0 },
  rudderCommands: [],
};
