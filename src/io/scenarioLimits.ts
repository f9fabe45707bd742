/**
 * Limits on scenario files and runs, in one place: the schema, the rules, the page's loader (worker)
 * and the CLI all read them here, and every message that refuses a value names the limit.
 */

/** The largest `rudder.maxDeg` a scenario may give, ° (a rudder beyond it is absurd). */
export const RUDDER_LIMIT_CAP_DEG = 70;
/** Longest scenario or ship name, characters (a name is repeated in every CSV row). */
export const MAX_NAME_LENGTH = 200;
/** Most ships in one scenario file (the page's traffic table is tested at 5 000). */
export const MAX_SHIPS = 10_000;
/** Step bounds, s: finer than 1 ms only costs time; coarser than 1 s misses a ship's turn. */
export const MIN_DT_S = 0.001;
export const MAX_DT_S = 1;
/** Longest run, s (≈ 116 days). */
export const MAX_DURATION_S = 1e7;
/** Heading bounds, degrees (files may use −90 for 270). */
export const MAX_ABS_HEADING_DEG = 360;
/** Widest ship relative to its length (harbour tugs reach ≈ 0.5; nothing afloat that steers is wider). */
export const MAX_BREADTH_TO_LENGTH = 0.6;
/** Shortest ship, m (a small model-basin hull). */
export const MIN_LENGTH_M = 1;
/** Longest ship, m (the largest ever built is 458 m). */
export const MAX_LENGTH_M = 600;
/** Widest ship, m (beside the breadth-to-length bound). */
export const MAX_BREADTH_M = 120;
/** Fastest approach speed, kn. */
export const MAX_SPEED_KN = 60;
/** Largest Nomoto K′ and T′ (non-dimensional; real ships stay well below). */
export const MAX_K_PRIME = 20;
export const MAX_T_PRIME = 100;
/** Start and waypoint latitudes within ±this, degrees (the tangent-plane track degenerates at the poles). */
export const MAX_ABS_LAT_DEG = 89;
/** Longitudes within ±this, degrees. */
export const MAX_ABS_LNG_DEG = 180;
/** Fastest sea current, kn (the strongest tidal races run ≈ 9–10 kn; no sea current runs faster). */
export const MAX_CURRENT_DRIFT_KN = 10;
/** Strongest mean wind and largest gust, kn (beyond any wind a ship sails in). */
export const MAX_WIND_KN = 100;
/** Most ships one scenario file's `"traffic"` may generate (the CLI's scale; it is tested with 10 000). */
export const MAX_TRAFFIC_SHIPS = 20_000;
/**
 * Most ships the page's Generate traffic form makes: the page is built and measured for 5 000
 * ships at once (the table, the canvas and the encounter worker are tested at that size); larger fleets run from a file or the CLI.
 */
export const MAX_PAGE_TRAFFIC_SHIPS = 5_000;
/** Widest traffic lane, m. */
export const MAX_LANE_WIDTH_M = 100_000;
/** Bounds of a generated ship's length-to-breadth range (a barge ≈ 3, a slender warship ≈ 10). */
export const MIN_LENGTH_TO_BREADTH = 2;
export const MAX_LENGTH_TO_BREADTH = 20;
/** Smallest K′ or T′ a generated range may start at (a range needs a positive floor). */
export const MIN_GENERATED_NOMOTO_PRIME = 0.01;
/** Smallest rudder limit a generated range may give, degrees. */
export const MIN_RUDDER_LIMIT_DEG = 1;
/** Encounter alarm bounds: CPA distance, m; TCPA, s (one day); how often to check, s. */
export const MAX_CPA_ALARM_M = 100_000;
export const MAX_TCPA_ALARM_S = 86_400;
export const MIN_CHECK_EVERY_S = 0.001;
export const MAX_CHECK_EVERY_S = 3_600;
/** Slowest approach speed, kn: below it a ship does not answer its rudder (and K-T is undefined at rest). */
export const MIN_SPEED_KN = 0.1;
/** Slowest rudder, °/s (slower and it never reaches a command within a run). */
export const MIN_RUDDER_RATE_DEG_PER_S = 0.01;
/** A rudder rate this large acts as an instantaneous rudder (JSON has no Infinity). */
export const MAX_RUDDER_RATE_DEG_PER_S = 1e9;
/**
 * Most steps × ships one CLI run does without `--allow-long` (≈ 2 minutes at ~400 000 ship-steps/s,
 * measured on these machines): a typo such as `durationS: 1e7` must not silently run for hours.
 */
export const MAX_SHIP_STEPS = 50_000_000;
/** Largest scenario file the page loads, bytes (a recorded 16-hour joystick run is ≈ 10 MB). */
export const MAX_PAGE_FILE_BYTES = 16 * 1024 * 1024;
/** Largest scenario file the CLI reads, bytes. */
export const MAX_CLI_FILE_BYTES = 64 * 1024 * 1024;
/** Deepest nesting of a scenario file (a valid one is 5 deep): checked before the schema recurses. */
export const MAX_JSON_DEPTH = 32;
/** Most JSON values (numbers, strings, objects, arrays) in one file: checked before the schema runs. */
export const MAX_JSON_VALUES = 5_000_000;
/** Most problems listed in one message (the rest are counted). */
export const MAX_ISSUES_SHOWN = 20;
