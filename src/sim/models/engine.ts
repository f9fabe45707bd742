/**
 * Engine telegraph orders and what they mean for each model.
 *
 * Orders (names as in scenario files and on the page): full/half/slow/dead slow ahead, stop, and
 * dead slow/slow/half/full astern. Each ahead order is a fraction of Full Ahead, and a ship's
 * scenario `speedKn` is its Full Ahead speed (the speed it starts at):
 *   - MMG ships: propeller revolutions n = fraction × n_full, n_full the revolutions that hold
 *     `speedKn` on a straight course (sim/models/mmg.ts solvePropRevs). The actual revolutions follow
 *     the ordered ones at a limited rate (propellerRevs.ts): from stop to full in ENGINE_RAMP_S.
 *   - Nomoto ships: commanded speed U_c = fraction × U_full, reached with a first-order response
 *     U̇ = (U_c − U)/T_U, T_U = T′_U·L/U_full; K = K′U/L and T = T′L/U follow the actual U.
 * Speed is about proportional to revolutions for a displacement ship in steady motion (thrust
 * ∝ n², resistance ∝ U²), so the same fraction serves both models.
 * The fractions are typical of the manoeuvring tables on merchant ships' pilot cards (IMO
 * Res. A.601(15) wheelhouse poster: engine orders with their revolutions and speeds): a chosen
 * representative set, not the data of one ship.
 * Astern orders (negative fractions):
 *   - MMG ships: negative revolutions n = fraction × n_full, ramped through zero at the same rate
 *     (Full Ahead → Full Astern takes 2·ENGINE_RAMP_S); the astern thrust is modelled in
 *     sim/models/mmg.ts (a documented simplification of the second quadrant: see ASTERN_THRUST_RATIO).
 *   - Nomoto ships: refused with a message. K = K′U/L and T = T′L/U are fitted for a ship with
 *     headway; with U < 0 the first-order yaw equation turns unstable (T < 0), so a Nomoto ship
 *     can be stopped (Stop: U → 0) but not driven astern.
 */
export const ENGINE_ORDERS = [
  'full_ahead',
  'half_ahead',
  'slow_ahead',
  'dead_slow_ahead',
  'stop',
  'dead_slow_astern',
  'slow_astern',
  'half_astern',
  'full_astern',
] as const;

export type EngineOrder = (typeof ENGINE_ORDERS)[number];

/** Fraction of Full Ahead revolutions (MMG) or speed (Nomoto) for each ahead order. */
export const ENGINE_ORDER_FRACTION: Readonly<Record<EngineOrder, number>> = {
  full_ahead: 1,
  half_ahead: 0.75,
  slow_ahead: 0.55,
  dead_slow_ahead: 0.4,
  stop: 0,
  dead_slow_astern: -0.4,
  slow_astern: -0.55,
  half_astern: -0.75,
  full_astern: -1,
};

/** Time for the propeller revolutions to go from stop to Full Ahead, s. */
export const ENGINE_RAMP_S = 30;

/** Default non-dimensional speed time constant T′_U of Nomoto ships (T_U = T′_U·L/U_full). */
export const DEFAULT_SPEED_T_PRIME = 20;

export interface EngineCommand {
  readonly atS: number;
  readonly order: EngineOrder;
}

export function isEngineOrder(s: string): s is EngineOrder {
  return (ENGINE_ORDERS as readonly string[]).includes(s);
}

/** The refusal of an astern order to a ship whose model has no astern (Nomoto). */
export const ASTERN_REFUSED =
  'astern is not modelled for Nomoto ships (K′ and T′ describe a ship with headway; use an MMG ship, or "stop")';

export function isAsternOrder(order: EngineOrder): boolean {
  return ENGINE_ORDER_FRACTION[order] < 0;
}

/**
 * Why this order cannot be given, or null if it can: an unknown name always; an astern order when
 * `asternSupported` is false (the ship's model has no astern: Nomoto). Without a model (the file
 * schema checks names first) only the name is checked.
 */
export function engineOrderError(order: string, asternSupported = true): string | null {
  if (!isEngineOrder(order)) return `must be one of ${ENGINE_ORDERS.join(', ')}`;
  if (!asternSupported && isAsternOrder(order)) return ASTERN_REFUSED;
  return null;
}

/** Whether a model can go astern: it has a propeller that turns both ways (MMG). */
export function supportsAstern(model: { readonly supportsAstern?: boolean }): boolean {
  return model.supportsAstern === true;
}
