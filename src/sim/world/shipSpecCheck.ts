/** A ship's spec checked before it joins a world, and its schedules in time order. */
import { engineOrderError, supportsAstern, type EngineCommand } from '../models/engine';
import type { RudderCommand, ShipSpec } from '../ship';
import { ParameterError, requireFinite, requirePositive } from '../validation';

/** Throws ParameterError naming the bad field; returns the rudder and engine schedules sorted by time. */
export function checkShipSpec(spec: ShipSpec): {
  readonly rudder: readonly RudderCommand[];
  readonly engine: readonly EngineCommand[];
} {
  requirePositive('lengthM', spec.lengthM);
  requirePositive('breadthM', spec.breadthM);
  // Infinity is allowed: an instantaneous rudder (closed-form checks).
  if (!(spec.rudder.rateRadPerS > 0))
    throw new ParameterError('rudder.rateRadPerS', 'must be > 0', spec.rudder.rateRadPerS);
  requirePositive('rudder.maxRad', spec.rudder.maxRad);
  if (spec.rudder.maxRad >= Math.PI / 2)
    throw new ParameterError('rudder.maxRad', 'must be < π/2', spec.rudder.maxRad);
  requireFinite('start.latRad', spec.start.latRad);
  requireFinite('start.lngRad', spec.start.lngRad);
  requireFinite('start.headingRad', spec.start.headingRad);
  if (Math.abs(spec.start.latRad) > Math.PI / 2)
    throw new ParameterError('start.latRad', 'must be within ±π/2', spec.start.latRad);
  const rudder = [...(spec.rudderCommands ?? [])].sort((a, b) => a.atS - b.atS);
  for (const c of rudder) {
    requireFinite('rudderCommands.atS', c.atS);
    requireFinite('rudderCommands.rad', c.rad);
  }
  const engine = [...(spec.engineCommands ?? [])].sort((a, b) => a.atS - b.atS);
  for (const c of engine) {
    requireFinite('engineCommands.atS', c.atS);
    const why = engineOrderError(c.order, supportsAstern(spec.model));
    if (why) throw new ParameterError('engineCommands.order', why, c.order);
  }
  return { rudder, engine };
}
