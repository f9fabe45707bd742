/**
 * AIS messages for traffic ships, wrapped in `!AIVDM` sentences as an AIS receiver outputs them:
 * type 1 (class A position report, 168 bits, one sentence) and type 5 (class A static and voyage
 * data, 424 bits, two sentences sharing a sequential message id). Bit layouts: ITU-R M.1371-5
 * Annex 8 §3.1 (type 1) and §3.3 (type 5); sentence: IEC 61162-1 VDM.
 */
import type { ShipSnapshot } from '../../sim/ship';
import { AisBitWriter } from './aisBits';
import { frameSentence } from './checksum';
import { cogDegOf, sogKnOf } from '../../sim/overGround';
import { degPerSToDegPerMin } from '../../units/units';

/** Navigational status 0: under way using engine. */
export const NAV_STATUS_UNDER_WAY = 0;
/** Ship type 70: cargo, all ships of this type (the simulator has no cargo model yet). */
export const SHIP_TYPE_CARGO = 70;
/** Payload characters per sentence: 60 keeps each sentence under NMEA's 82-character limit. */
const MAX_PAYLOAD_CHARS = 60;

/**
 * AIS ROT field from °/min: ROT_AIS = 4.733·√|ROT| with the sign of ROT, rounded; ±126 means
 * 708 °/min or more (the sim always has a turn indicator, so ±127 "no TI" is never sent).
 */
export function aisRotField(rotDegPerMin: number): number {
  const v = Math.round(4.733 * Math.sqrt(Math.abs(rotDegPerMin)));
  return Math.sign(rotDegPerMin) * Math.min(126, v);
}

/** SOG in 0.1 kn steps; 1022 = 102.2 kn or more. */
const sogField = (kn: number): number => Math.min(1022, Math.round(Math.max(0, kn) * 10));
/** 0.1° steps in [0, 3599]. */
const cogField = (deg: number): number => Math.round(deg * 10) % 3600;
/** Whole degrees in [0, 359]. */
const headingField = (deg: number): number => Math.round(deg) % 360;

export interface PositionReport {
  readonly mmsi: number;
  readonly ship: ShipSnapshot;
  /** UTC second of the report (0–59). */
  readonly utcSecond: number;
}

/** The 168 bits of a type 1 position report. */
export function positionReportBits(r: PositionReport): AisBitWriter {
  const s = r.ship;
  return new AisBitWriter()
    .uint(1, 6) // message type
    .uint(0, 2) // repeat indicator
    .uint(r.mmsi, 30)
    .uint(NAV_STATUS_UNDER_WAY, 4)
    .int(aisRotField(degPerSToDegPerMin(s.rotDegPerS)), 8)
    .uint(sogField(sogKnOf(s)), 10)
    .uint(1, 1) // position accuracy: high (DGNSS-grade; the sim's position is exact)
    .int(Math.round(s.lngDeg * 600_000), 28) // 1/10 000 min
    .int(Math.round(s.latDeg * 600_000), 27)
    .uint(cogField(cogDegOf(s)), 12)
    .uint(headingField(s.headingDeg), 9)
    .uint(r.utcSecond, 6)
    .uint(0, 2) // special manoeuvre: not available
    .uint(0, 3) // spare
    .uint(0, 1) // RAIM not in use
    .uint(0, 19); // radio status (SOTDMA sync state 0, slot timeout 0)
}

export interface StaticReport {
  readonly mmsi: number;
  readonly callSign: string;
  readonly ship: ShipSnapshot;
}

/**
 * Bow/stern/port/starboard distances (m) from the reference point, which is the ship's simulated
 * position: the hull's centre. Capped at the fields' widths (511 m, 63 m).
 */
export function aisDimensions(lengthM: number, breadthM: number) {
  const bow = Math.min(511, Math.round(lengthM / 2));
  const stern = Math.min(511, Math.max(0, Math.round(lengthM) - bow));
  const port = Math.min(63, Math.round(breadthM / 2));
  const starboard = Math.min(63, Math.max(0, Math.round(breadthM) - port));
  return { bow, stern, port, starboard };
}

/** The 424 bits of a type 5 static and voyage report. */
export function staticReportBits(r: StaticReport): AisBitWriter {
  const d = aisDimensions(r.ship.lengthM, r.ship.breadthM);
  return new AisBitWriter()
    .uint(5, 6)
    .uint(0, 2)
    .uint(r.mmsi, 30)
    .uint(0, 2) // AIS version: ITU-R M.1371-1
    .uint(0, 30) // IMO number: not available
    .text(r.callSign, 7)
    .text(r.ship.name, 20)
    .uint(SHIP_TYPE_CARGO, 8)
    .uint(d.bow, 9)
    .uint(d.stern, 9)
    .uint(d.port, 6)
    .uint(d.starboard, 6)
    .uint(1, 4) // EPFD: GPS
    .uint(0, 4) // ETA month: not available
    .uint(0, 5) // day
    .uint(24, 5) // hour
    .uint(60, 6) // minute
    .uint(0, 8) // draught: not available
    .text('', 20) // destination: not available
    .uint(0, 1) // DTE: available
    .uint(0, 1); // spare
}

/**
 * The `!AIVDM` sentences carrying one message: one sentence when the payload fits, else
 * fragments numbered 1…n sharing `sequenceId` (0–9); the fill bits go on the last fragment.
 */
export function vdmSentences(bits: AisBitWriter, channel: 'A' | 'B', sequenceId: number): string[] {
  const { payload, fillBits } = bits.armour();
  const parts: string[] = [];
  for (let i = 0; i < payload.length; i += MAX_PAYLOAD_CHARS) {
    parts.push(payload.slice(i, i + MAX_PAYLOAD_CHARS));
  }
  const n = parts.length;
  const seq = n > 1 ? String(sequenceId) : '';
  return parts.map((p, i) =>
    frameSentence(`AIVDM,${n},${i + 1},${seq},${channel},${p},${i === n - 1 ? fillBits : 0}`, '!'),
  );
}
