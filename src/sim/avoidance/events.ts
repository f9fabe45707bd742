/** What an avoidance decision announces; the world turns these into events-CSV rows (names fixed by DESIGN.md). */

export const EVENT_NONE = 0;
export const EVENT_AVOID_HEAD_ON = 1;
export const EVENT_AVOID_CROSSING = 2;
export const EVENT_AVOID_OVERTAKING = 3;
export const EVENT_AVOID_STAND_ON = 4;
export const EVENT_RESUME = 5;

/** The events-CSV `kind` of each code (index = code; '' for none). */
export const AVOIDANCE_EVENT_NAMES = [
  '',
  'avoid_head_on',
  'avoid_crossing',
  'avoid_overtaking',
  'avoid_stand_on',
  'resume',
] as const;
