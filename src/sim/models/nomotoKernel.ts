/**
 * The batch stepping kernel for Nomoto ships (sim/models/nomoto.ts): one flat loop over the world's
 * columns that does, per ship, exactly what the generic path (Rk4 over NomotoModel.derivatives
 * with the rudder ramp, then the spherical offset) does — the same floating-point expressions in
 * the same order, so results are bit-for-bit those of the generic path — without closures, calls
 * per derivative or per-ship objects:
 *   - the rudder ramp (sim/models/rudder.ts `rudderAfter`) is evaluated once per RK4 stage time
 *     (τ = 0, h/2, h) instead of in each of the four derivative calls, and not at all when the
 *     rudder stands at its command; a step in which the ramp ends is split there (as the generic
 *     kernel, sim/world/systems/modelKernel.ts, does);
 *   - T·ṙ + r = K·δ, ṅ = U cos ψ, ė = U sin ψ, ψ̇ = r are integrated by classical RK4 in locals;
 *   - the step's north/east displacement is left in the step columns for the world's position
 *     pass on the sphere (geo/spherical.ts `offsetAllRad`).
 */
import type { ShipColumns } from '../shipColumns';

/**
 * Advances the ships listed in `lane[0..count)` by one step `dt`. `states[i]` is ship i's state
 * vector [north, east, ψ, r]; its north/east change is written to `stepNorthM`/`stepEastM`.
 */
export function stepNomotoShips(
  c: ShipColumns,
  states: readonly Float64Array[],
  lane: Int32Array,
  count: number,
  dt: number,
): void {
  const { rudderRad, commandRad, rateRadPerS, kPerS, tS, speedMps, speedCommandMps, stepNorthM, stepEastM } =
    c;
  for (let k = 0; k < count; k++) {
    const i = lane[k];
    const y = states[i];
    if (speedMps[i] !== speedCommandMps[i]) {
      stepSpeedChange(c, y, i, dt);
      continue;
    }
    const cmd = commandRad[i];
    const w = rateRadPerS[i];
    const K = kPerS[i];
    const T = tS[i];
    const U = speedMps[i];
    const x0 = y[0];
    const e0 = y[1];
    let x = x0;
    let e = e0;
    let p = y[2];
    let q = y[3];
    let start = rudderRad[i];
    const gap = Math.abs(cmd - start);
    const kink = w === Infinity ? 0 : gap / w;
    const split = gap > 0 && kink > 0 && kink < dt;
    let h = split ? kink : dt;
    for (;;) {
      // rudderAfter(start, cmd, w, τ) at τ = 0, h/2, h.
      const h2 = h / 2;
      let d0 = cmd;
      let dm = cmd;
      let d1 = cmd;
      if (w !== Infinity && start !== cmd) {
        const diff = cmd - start;
        let m = w * 0;
        d0 = diff > m ? start + m : diff < -m ? start - m : cmd;
        m = w * h2;
        dm = diff > m ? start + m : diff < -m ? start - m : cmd;
        m = w * h;
        d1 = diff > m ? start + m : diff < -m ? start - m : cmd;
      }
      const n1 = U * Math.cos(p);
      const e1 = U * Math.sin(p);
      const q1 = (K * d0 - q) / T;
      let pt = p + h2 * q;
      let qt = q + h2 * q1;
      const n2 = U * Math.cos(pt);
      const e2 = U * Math.sin(pt);
      const p2 = qt;
      const q2 = (K * dm - qt) / T;
      pt = p + h2 * p2;
      qt = q + h2 * q2;
      const n3 = U * Math.cos(pt);
      const e3 = U * Math.sin(pt);
      const p3 = qt;
      const q3 = (K * dm - qt) / T;
      pt = p + h * p3;
      qt = q + h * q3;
      const n4 = U * Math.cos(pt);
      const e4 = U * Math.sin(pt);
      const q4 = (K * d1 - qt) / T;
      const h6 = h / 6;
      x += h6 * (n1 + 2 * n2 + 2 * n3 + n4);
      e += h6 * (e1 + 2 * e2 + 2 * e3 + e4);
      p += h6 * (q + 2 * p2 + 2 * p3 + qt);
      q += h6 * (q1 + 2 * q2 + 2 * q3 + q4);
      if (split && start !== cmd) {
        // The ramp ended at `kink`: the rest of the step at the command.
        start = cmd;
        h = dt - kink;
        continue;
      }
      rudderRad[i] = split ? cmd : d1;
      break;
    }
    y[0] = x;
    y[1] = e;
    y[2] = p;
    y[3] = q;
    stepNorthM[i] = x - x0;
    stepEastM[i] = e - e0;
  }
}

/**
 * One step of a Nomoto ship whose speed is changing (an engine order): RK4 over
 * [north, east, ψ, r, U] with U̇ = (U_c − U)/T_U and K = K′U/L, T = T′L/U at each stage, the
 * rudder ramp as above. Once U is within 1e-9 of U_c it is set to U_c and the ship is back on the
 * constant-speed path, with K and T computed as nomoto.ts `nomotoIndices` does.
 */
function stepSpeedChange(c: ShipColumns, y: Float64Array, i: number, dt: number): void {
  const cmd = c.commandRad[i];
  const w = c.rateRadPerS[i];
  const kP = c.kPrime[i];
  const tP = c.tPrime[i];
  const L = c.lengthM[i];
  const Uc = c.speedCommandMps[i];
  const tau = c.speedTauS[i];
  const x0 = y[0];
  const e0 = y[1];
  let x = x0;
  let e = e0;
  let p = y[2];
  let q = y[3];
  let U = c.speedMps[i];
  let start = c.rudderRad[i];
  const gap = Math.abs(cmd - start);
  const kink = w === Infinity ? 0 : gap / w;
  const split = gap > 0 && kink > 0 && kink < dt;
  let h = split ? kink : dt;
  const f = (pp: number, qq: number, uu: number, d: number, out: Float64Array) => {
    out[0] = uu * Math.cos(pp);
    out[1] = uu * Math.sin(pp);
    out[2] = qq;
    out[3] = (((kP * uu) / L) * d - qq) / ((tP * L) / uu);
    out[4] = (Uc - uu) / tau;
  };
  for (;;) {
    const h2 = h / 2;
    let d0 = cmd;
    let dm = cmd;
    let d1 = cmd;
    if (w !== Infinity && start !== cmd) {
      const diff = cmd - start;
      let m = w * 0;
      d0 = diff > m ? start + m : diff < -m ? start - m : cmd;
      m = w * h2;
      dm = diff > m ? start + m : diff < -m ? start - m : cmd;
      m = w * h;
      d1 = diff > m ? start + m : diff < -m ? start - m : cmd;
    }
    f(p, q, U, d0, k1);
    f(p + h2 * k1[2], q + h2 * k1[3], U + h2 * k1[4], dm, k2);
    f(p + h2 * k2[2], q + h2 * k2[3], U + h2 * k2[4], dm, k3);
    f(p + h * k3[2], q + h * k3[3], U + h * k3[4], d1, k4);
    const h6 = h / 6;
    x += h6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    e += h6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
    p += h6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
    q += h6 * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3]);
    U += h6 * (k1[4] + 2 * k2[4] + 2 * k3[4] + k4[4]);
    if (split && start !== cmd) {
      start = cmd;
      h = dt - kink;
      continue;
    }
    c.rudderRad[i] = split ? cmd : d1;
    break;
  }
  if (Uc > 0 && Math.abs(U - Uc) <= 1e-9 * Uc) U = Uc;
  y[0] = x;
  y[1] = e;
  y[2] = p;
  y[3] = q;
  c.speedMps[i] = U;
  c.kPerS[i] = (kP * U) / L;
  c.tS[i] = (tP * L) / U;
  c.stepNorthM[i] = x - x0;
  c.stepEastM[i] = e - e0;
}

const k1 = new Float64Array(5);
const k2 = new Float64Array(5);
const k3 = new Float64Array(5);
const k4 = new Float64Array(5);
