/**
 * The tag of a test that holds a wall-clock bound (a restore in under 2 s, a jump in under 1 s, a
 * throttled frame's notice). playwright.config.ts runs these after every other test, one at a time,
 * so no second browser shares the machine while they are timed.
 */
export const TIMED = { tag: '@timed' } as const;
