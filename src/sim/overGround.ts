import type { ShipSnapshot } from './ship';

/** Over ground (with the current) when the snapshot has it: what a GPS or AIS reports. */
export const sogKnOf = (s: ShipSnapshot): number => s.sogKn ?? s.speedKn;
export const cogDegOf = (s: ShipSnapshot): number => s.cogDeg ?? s.courseDeg;
