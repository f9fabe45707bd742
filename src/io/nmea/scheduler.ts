/**
 * Turns world snapshots into the NMEA 0183 / AIS sentence stream a plotter expects, driven by the
 * snapshots' SIMULATED time (never a clock): the own ship's GPS/gyro/ROT/rudder set once per
 * simulated second, and for every other ship an AIS type 5 at once and every 6 min, type 1 at the
 * class A interval for its speed and turning (reportingIntervals.ts). Feed it every frame's
 * snapshot; it returns the sentences due since the last call (at most one set per ship per call, so
 * a very fast run reports at the frame rate instead of sending stale duplicates).
 *
 * The own ship is the first ship whose role is "own" (absent role = own) and is not a ghost; every
 * other ship except ghosts is AIS traffic — a second "own" ship is still a ship on the plotter.
 */
import type { ShipSnapshot, WorldSnapshot } from '../../sim/ship';
import { positionReportBits, staticReportBits, vdmSentences } from './aisMessages';
import { simCallSign, simMmsi } from './mmsi';
import { ownShipSentences } from './ownShip';
import { sogKnOf } from '../../sim/overGround';
import { classAIntervalS, OWN_SHIP_INTERVAL_S, STATIC_INTERVAL_S } from './reportingIntervals';
import { DEFAULT_START_UTC_MS, utcMsAt } from './utcTime';

export interface NmeaSchedulerOptions {
  /** UTC time (ms since epoch) of simulated t = 0. */
  readonly startUtcMs?: number;
}

interface TargetTimes {
  nextPositionS: number;
  nextStaticS: number;
}

/** The own ship of a snapshot (see the header), or undefined when every ship is traffic. */
export function ownShipOf(world: WorldSnapshot): ShipSnapshot | undefined {
  return world.ships.find((s) => (s.role ?? 'own') === 'own' && s.ghostOf === undefined);
}

export class NmeaScheduler {
  private readonly startUtcMs: number;
  private lastTS = Number.NEGATIVE_INFINITY;
  private nextOwnS = 0;
  private targets = new Map<number, TargetTimes>();
  private channel: 'A' | 'B' = 'A';
  private sequenceId = 0;

  constructor(options: NmeaSchedulerOptions = {}) {
    this.startUtcMs = options.startUtcMs ?? DEFAULT_START_UTC_MS;
  }

  /** The sentences due at this snapshot's time. Time going backwards (a reset) restarts the cycle. */
  update(world: WorldSnapshot): string[] {
    const t = world.tS;
    if (t < this.lastTS) this.reset();
    this.lastTS = t;
    const utcMs = utcMsAt(t, this.startUtcMs);
    const out: string[] = [];
    const own = ownShipOf(world);
    if (own && t >= this.nextOwnS) {
      out.push(...ownShipSentences(own, utcMs));
      this.nextOwnS = (Math.floor(t / OWN_SHIP_INTERVAL_S) + 1) * OWN_SHIP_INTERVAL_S;
    }
    for (const s of world.ships) {
      if (s === own || s.ghostOf !== undefined) continue;
      let times = this.targets.get(s.index);
      if (!times) {
        times = { nextPositionS: t, nextStaticS: t };
        this.targets.set(s.index, times);
      }
      const mmsi = simMmsi(s.index);
      if (t >= times.nextStaticS) {
        out.push(...this.send(staticReportBits({ mmsi, callSign: simCallSign(mmsi), ship: s })));
        times.nextStaticS = t + STATIC_INTERVAL_S;
      }
      if (t >= times.nextPositionS) {
        const utcSecond = Math.floor(utcMs / 1000) % 60;
        out.push(...this.send(positionReportBits({ mmsi, ship: s, utcSecond })));
        times.nextPositionS = t + classAIntervalS(sogKnOf(s), s.rotDegPerS);
      }
    }
    return out;
  }

  private send(bits: ReturnType<typeof positionReportBits>): string[] {
    const sentences = vdmSentences(bits, this.channel, this.sequenceId);
    this.channel = this.channel === 'A' ? 'B' : 'A';
    if (sentences.length > 1) this.sequenceId = (this.sequenceId + 1) % 10;
    return sentences;
  }

  private reset(): void {
    this.nextOwnS = 0;
    this.targets = new Map();
  }
}
