/**
 * What the avoidance system keeps per ship besides the decider's own state (AvoidanceState): each
 * ship's settings (none = keeps no lookout), the speed her orders give (frozen while she acts, so
 * a speed reduction is a fraction of it, not of itself) and the engine order she had before
 * avoidance changed it. Plain columns, so a checkpoint can take them as numbers.
 */
import type { AvoidanceSettings } from '../../avoidance/settings';

/** No engine order of ours in force. */
export const NO_ORDER = -1;

/** Numbers per ship in the packed form (packRow / unpackRow). */
export const AVOIDANCE_SHIP_NUMBERS = 6;

export class AvoidanceShips {
  count = 0;
  /** Per ship: her settings, or null (no lookout). */
  readonly settings: (AvoidanceSettings | null)[] = [];
  /** Ships with settings. */
  enabledCount = 0;
  /** Her speed over ground when she last sailed on her orders, m/s. */
  baseSpeedMps = new Float64Array(0);
  /** ENGINE_ORDERS index she had before avoidance gave one, or NO_ORDER. */
  baseOrder = new Int32Array(0);

  resize(n: number): void {
    if (n > this.baseSpeedMps.length) {
      const cap = Math.max(n, 2 * this.baseSpeedMps.length, 8);
      const s = new Float64Array(cap);
      s.set(this.baseSpeedMps);
      this.baseSpeedMps = s;
      const o = new Int32Array(cap).fill(NO_ORDER);
      o.set(this.baseOrder);
      this.baseOrder = o;
    }
    while (this.settings.length < n) this.settings.push(null);
    this.count = n;
  }

  set(i: number, s: AvoidanceSettings | null): void {
    this.enabledCount += (s ? 1 : 0) - (this.settings[i] ? 1 : 0);
    this.settings[i] = s;
  }

  /** Row i as numbers: enabled, safeCpaM, horizonS, standOnActS, baseSpeedMps, baseOrder. */
  packRow(i: number, out: Float64Array, at: number): void {
    const s = this.settings[i];
    out[at] = s ? 1 : 0;
    out[at + 1] = s ? s.safeCpaM : 0;
    out[at + 2] = s ? s.horizonS : 0;
    out[at + 3] = s ? s.standOnActS : 0;
    out[at + 4] = this.baseSpeedMps[i];
    out[at + 5] = this.baseOrder[i];
  }

  /** The settings a packed row holds (null: none). */
  static settingsOf(v: Float64Array, at: number): AvoidanceSettings | null {
    return v[at] === 1
      ? { rules: 'colreg', safeCpaM: v[at + 1], horizonS: v[at + 2], standOnActS: v[at + 3] }
      : null;
  }
}
