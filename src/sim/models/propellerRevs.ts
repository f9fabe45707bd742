/**
 * The propeller revolutions' rate limit (models with a propeller: MMG): the revolutions in use
 * follow the ordered ones at a fixed rate, stop to Full Ahead in ENGINE_RAMP_S (engine.ts), and
 * stand still within a step (the model sees one value per step). Revolutions in 1/s, rate in 1/s².
 */

/** Revolutions `dtS` seconds after they were `nowRevPerS`, moving toward `orderedRevPerS`. */
export function propRevsAfter(
  nowRevPerS: number,
  orderedRevPerS: number,
  rateRevPerS2: number,
  dtS: number,
): number {
  if (rateRevPerS2 === Infinity) return orderedRevPerS;
  const diff = orderedRevPerS - nowRevPerS;
  const maxMove = rateRevPerS2 * dtS;
  if (diff > maxMove) return nowRevPerS + maxMove;
  if (diff < -maxMove) return nowRevPerS - maxMove;
  return orderedRevPerS;
}
