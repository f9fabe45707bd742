/**
 * Classical 4th-order Runge–Kutta over a state vector, in place and allocation-free:
 * the scratch vectors are allocated once per state size and reused for every step.
 */

/** dy/dt at time `tauS` after the start of the step, written into `dydt`. */
export type Derivatives = (tauS: number, y: Float64Array, dydt: Float64Array) => void;

export class Rk4 {
  private readonly k1: Float64Array;
  private readonly k2: Float64Array;
  private readonly k3: Float64Array;
  private readonly k4: Float64Array;
  private readonly tmp: Float64Array;

  constructor(readonly size: number) {
    this.k1 = new Float64Array(size);
    this.k2 = new Float64Array(size);
    this.k3 = new Float64Array(size);
    this.k4 = new Float64Array(size);
    this.tmp = new Float64Array(size);
  }

  /** Advances `y` (length `size`) by `dtS` in place. */
  step(f: Derivatives, y: Float64Array, dtS: number): void {
    const { k1, k2, k3, k4, tmp, size: n } = this;
    const h2 = dtS / 2;
    f(0, y, k1);
    for (let i = 0; i < n; i++) tmp[i] = y[i] + h2 * k1[i];
    f(h2, tmp, k2);
    for (let i = 0; i < n; i++) tmp[i] = y[i] + h2 * k2[i];
    f(h2, tmp, k3);
    for (let i = 0; i < n; i++) tmp[i] = y[i] + dtS * k3[i];
    f(dtS, tmp, k4);
    const h6 = dtS / 6;
    for (let i = 0; i < n; i++) y[i] += h6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}
