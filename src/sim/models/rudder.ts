/**
 * Rate- and angle-limited rudder actuator (steering gear). The actual rudder angle moves toward the
 * command at the rudder velocity and never beyond ±max; the command itself is clamped to ±max.
 * Between two steps the angle is an exact ramp, so `rudderAfter(…, τ)` gives the angle at any time
 * inside a step — RK4's stages see the true rudder, whatever the step size.
 * Radians and rad/s. A rate of +Infinity is an instantaneous rudder.
 */

/** Maximum rudder angle either side of a ship that does not say (scenario `rudder.maxDeg`), °:
 * the one place it lives (the form, the schema and the panels read it here). */
export const DEFAULT_MAX_RUDDER_DEG = 35;

/** The command within ±max: the world applies it once to every command (app/run/helm.ts before a run). */
export function clampCommand(commandRad: number, maxRad: number): number {
  return commandRad > maxRad ? maxRad : commandRad < -maxRad ? -maxRad : commandRad;
}

/** Rudder angle `tauS` seconds after it was `angleRad`, moving toward the (clamped) command. */
export function rudderAfter(angleRad: number, commandRad: number, rateRadPerS: number, tauS: number): number {
  if (rateRadPerS === Infinity) return commandRad;
  const diff = commandRad - angleRad;
  const maxMove = rateRadPerS * tauS;
  if (diff > maxMove) return angleRad + maxMove;
  if (diff < -maxMove) return angleRad - maxMove;
  return commandRad;
}
