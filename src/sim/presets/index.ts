/**
 * Built-in MMG parameter sets by name, and the one entry point the scenario loader calls to build
 * an MMG ship: `createMmgModel({ preset | params, speedMps, lengthM, breadthM })`.
 */
import { MMG_PARAM_KEYS, MmgModel, type MmgParams } from '../models/mmg';
import { ParameterError, requirePositive } from '../validation';
import { KVLCC2, KVLCC2_WINDAGE } from './kvlcc2';
import { IsherwoodWind, type Windage } from '../environment/wind';

export { KVLCC2, KVLCC2_WINDAGE } from './kvlcc2';

/** Above-water geometry of each preset that has one (wind loads). */
export const MMG_PRESET_WINDAGE: Readonly<Record<string, Windage>> = { KVLCC2: KVLCC2_WINDAGE };

/** Preset name (as written in a scenario file) → parameter set. */
export const MMG_PRESETS: Readonly<Record<string, MmgParams>> = { KVLCC2 };

export const MMG_PRESET_NAMES: readonly string[] = Object.keys(MMG_PRESETS);

export interface CreateMmgModelInput {
  /** Name of a built-in parameter set (see MMG_PRESET_NAMES). */
  readonly preset?: string;
  /** A full parameter set, keys as in MmgParams (ignored if `preset` is given). */
  readonly params?: Readonly<Record<string, number>>;
  /** Approach speed, m/s: the initial speed, and propeller revolutions are solved to hold it. */
  readonly speedMps: number;
  /** The scenario's ship length, m: must match the preset's (or the params' lengthM). */
  readonly lengthM?: number;
  /** The scenario's ship breadth, m: must match the preset's (or the params' breadthM). */
  readonly breadthM?: number;
}

/** Relative tolerance for "the same dimension" (a file may round 320 m to 320.0001). */
const DIM_TOL = 1e-6;

function sameDim(a: number, b: number): boolean {
  return Math.abs(a - b) <= DIM_TOL * Math.max(Math.abs(a), Math.abs(b));
}

/** Checks that a `params` record from a file is a complete, known parameter set. */
export function mmgParamsFromRecord(rec: Readonly<Record<string, number>>): MmgParams {
  const known = new Set<string>(MMG_PARAM_KEYS);
  for (const k of Object.keys(rec))
    if (!known.has(k)) throw new ParameterError(`params.${k}`, 'is not an MMG parameter', rec[k]);
  for (const k of MMG_PARAM_KEYS)
    if (typeof rec[k] !== 'number') throw new ParameterError(`params.${k}`, 'is missing', rec[k]);
  return rec as unknown as MmgParams;
}

/**
 * An MMG ship model from a preset name or a full parameter set. Throws ParameterError (field named)
 * on an unknown preset, an incomplete parameter set, or a length/breadth that differs from the
 * preset's — a preset's coefficients belong to its hull, so the dimensions cannot be changed.
 */
export function createMmgModel(input: CreateMmgModelInput): MmgModel {
  requirePositive('speedMps', input.speedMps);
  let params: MmgParams;
  let what: string;
  if (input.preset !== undefined) {
    const p = MMG_PRESETS[input.preset];
    if (!p)
      throw new ParameterError(
        'preset',
        `unknown MMG preset (known: ${MMG_PRESET_NAMES.join(', ')})`,
        input.preset,
      );
    params = p;
    what = `preset ${input.preset}`;
  } else if (input.params !== undefined) {
    params = mmgParamsFromRecord(input.params);
    what = 'params';
  } else throw new ParameterError('preset', 'give a preset name or a full params set', undefined);
  if (input.lengthM !== undefined && !sameDim(input.lengthM, params.lengthM))
    throw new ParameterError('lengthM', `must be ${params.lengthM} m for MMG ${what}`, input.lengthM);
  if (input.breadthM !== undefined && !sameDim(input.breadthM, params.breadthM))
    throw new ParameterError('breadthM', `must be ${params.breadthM} m for MMG ${what}`, input.breadthM);
  const windage = input.preset !== undefined ? MMG_PRESET_WINDAGE[input.preset] : undefined;
  return new MmgModel(params, {
    speedMps: input.speedMps,
    wind: windage ? new IsherwoodWind(windage) : undefined,
  });
}
