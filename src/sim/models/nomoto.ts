/**
 * Nomoto's first-order K-T steering model (Nomoto, Taguchi, Honda & Hirano 1957, "On the steering
 * qualities of ships", Int. Shipbuilding Progress 4(35)):
 *
 *     T·ṙ + r = K·δ,     K = K′·U/L  [1/s],   T = T′·L/U  [s]
 *
 * with U the (constant) speed in m/s, L the ship length in m, δ the rudder angle in rad and r the
 * rate of turn in rad/s. The ship moves at U along its heading (no sway, no speed loss):
 *     ṅ = U·cos ψ,  ė = U·sin ψ,  ψ̇ = r.
 * Closed forms for a step rudder δ from rest: r(t) = Kδ(1 − e^(−t/T)),
 * ψ(t) = ψ0 + Kδ(t − T(1 − e^(−t/T))); steady turning radius U/(Kδ).
 */
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R, type ShipModel } from '../ship';
import { requirePositive } from '../validation';

export interface NomotoParams {
  /** Non-dimensional gain index K′ (–). */
  readonly kPrime: number;
  /** Non-dimensional time constant T′ (–). */
  readonly tPrime: number;
  /** Ship length L, m. */
  readonly lengthM: number;
  /** Ship speed U, m/s (> 0: K and T are undefined at rest). */
  readonly speedMps: number;
}

/** Dimensional indices from the non-dimensional ones. */
export function nomotoIndices(p: NomotoParams): { kPerS: number; tS: number } {
  return { kPerS: (p.kPrime * p.speedMps) / p.lengthM, tS: (p.tPrime * p.lengthM) / p.speedMps };
}

export function validateNomoto(p: NomotoParams): void {
  requirePositive('kPrime', p.kPrime);
  requirePositive('tPrime', p.tPrime);
  requirePositive('lengthM', p.lengthM);
  requirePositive('speedMps', p.speedMps);
}

export class NomotoModel implements ShipModel {
  readonly type = 'nomoto';
  readonly stateSize = 4;
  readonly lengthM: number;
  readonly speed: number;
  /** K, 1/s */
  readonly kPerS: number;
  /** T, s */
  readonly tS: number;

  constructor(readonly params: NomotoParams) {
    validateNomoto(params);
    const { kPerS, tS } = nomotoIndices(params);
    this.lengthM = params.lengthM;
    this.speed = params.speedMps;
    this.kPerS = kPerS;
    this.tS = tS;
  }

  initState(out: Float64Array, headingRad: number): void {
    out[IDX_NORTH] = 0;
    out[IDX_EAST] = 0;
    out[IDX_PSI] = headingRad;
    out[IDX_R] = 0;
  }

  derivatives(y: Float64Array, rudderRad: number, dydt: Float64Array): void {
    const psi = y[IDX_PSI];
    const r = y[IDX_R];
    dydt[IDX_NORTH] = this.speed * Math.cos(psi);
    dydt[IDX_EAST] = this.speed * Math.sin(psi);
    dydt[IDX_PSI] = r;
    dydt[IDX_R] = (this.kPerS * rudderRad - r) / this.tS;
  }

  speedMps(): number {
    return this.speed;
  }

  driftRad(): number {
    return 0;
  }
}
