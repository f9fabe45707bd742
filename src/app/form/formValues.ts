/**
 * What the ship-and-start form gives the app: its numbers by field id, the model picked and the
 * ghost choice. A type of the app (the form in ui/ fills it in), so app/ never imports from ui/.
 */
export type FieldId =
  | 'latDeg'
  | 'lngDeg'
  | 'kPrime'
  | 'tPrime'
  | 'lengthM'
  | 'breadthM'
  | 'speedKn'
  | 'headingDeg'
  | 'rudderRateDegPerS'
  | 'rudderCommandDeg';

/** The ship model picked in the form (the FieldId numbers give its size, speed and start). */
export type ModelChoice = { readonly type: 'nomoto' } | { readonly type: 'mmg'; readonly preset: string };

/**
 * The form's numbers, plus the model picked (default Nomoto K-T) and whether a ghost of the other
 * model runs beside the own ship.
 */
export type FieldValues = Record<FieldId, number> & {
  readonly model?: ModelChoice;
  readonly ghost?: boolean;
};
