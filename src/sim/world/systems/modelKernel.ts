/**
 * The model kernel system: every ship that is not on the Nomoto batch kernel (MMG, recorded
 * tracks, any ShipModel) by classical RK4 over its model's derivatives, with the exact rudder ramp
 * inside the step. Before its step each model is given the propeller revolutions in use and, in a
 * world with an environment, the wind and the current at the ship.
 */
import { Rk4, type Derivatives } from '../../models/rk4';
import { rudderAfter } from '../../models/rudder';
import { IDX_EAST, IDX_NORTH, type ShipModel } from '../../ship';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class ModelKernelSystem implements StepSystem {
  private readonly solvers = new Map<number, Rk4>();
  // The ship the RK4 right-hand side is evaluating, and its rudder ramp.
  private curModel: ShipModel | null = null;
  private curRudderRad = 0;
  private curCommandRad = 0;
  private curRateRadPerS = 0;
  /** The RK4 right-hand side of the current ship: its model with the rudder angle at τ. */
  private readonly deriv: Derivatives = (tauS, y, dydt) => {
    (this.curModel as ShipModel).derivatives(
      y,
      rudderAfter(this.curRudderRad, this.curCommandRad, this.curRateRadPerS, tauS),
      dydt,
    );
  };

  /** `ambient`: whether the world has a current or a wind (the models are then told them). */
  constructor(
    private readonly store: ShipStore,
    private readonly ambient: boolean,
  ) {}

  /** A solver for a state of `size` entries, made once (per size, not per ship). */
  addStateSize(size: number): void {
    if (!this.solvers.has(size)) this.solvers.set(size, new Rk4(size));
  }

  run(_tS: number, dtS: number): void {
    const s = this.store;
    const c = s.cols;
    const lane = s.genericLane;
    for (let k = 0; k < lane.count; k++) {
      const i = lane.ships[k];
      const m = s.models[i];
      if (m.setPropRevs) m.setPropRevs(c.propRevPerS[i]);
      if (this.ambient && m.setAmbient)
        m.setAmbient(s.windNorthMps, s.windEastMps, c.currentNorthMps[i], c.currentEastMps[i]);
      this.stepShip(i, dtS);
    }
  }

  /** One step of one ship by RK4 over its model's derivatives. */
  private stepShip(i: number, dt: number): void {
    const s = this.store;
    const c = s.cols;
    const y = s.states[i];
    const n0 = y[IDX_NORTH];
    const e0 = y[IDX_EAST];
    const command = c.commandRad[i];
    const rate = c.rateRadPerS[i];
    this.curModel = s.models[i];
    this.curRudderRad = c.rudderRad[i];
    this.curCommandRad = command;
    this.curRateRadPerS = rate;
    const rk = this.solvers.get(y.length) as Rk4;
    // If the rudder reaches its command inside this step, the ramp has a kink there: split the
    // step at the kink so each RK4 step sees a smooth rudder (keeps 4th order; a very fast rudder
    // then reproduces the instantaneous-rudder closed form).
    const gap = Math.abs(command - c.rudderRad[i]);
    const kinkS = rate === Infinity ? 0 : gap / rate;
    if (gap > 0 && kinkS > 0 && kinkS < dt) {
      rk.step(this.deriv, y, kinkS);
      this.curRudderRad = command;
      rk.step(this.deriv, y, dt - kinkS);
      c.rudderRad[i] = command;
    } else {
      rk.step(this.deriv, y, dt);
      c.rudderRad[i] = rudderAfter(c.rudderRad[i], command, rate, dt);
    }
    c.stepNorthM[i] = y[IDX_NORTH] - n0;
    c.stepEastM[i] = y[IDX_EAST] - e0;
  }
}
