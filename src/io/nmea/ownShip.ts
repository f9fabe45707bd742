/**
 * NMEA 0183 sentences for the own ship, as a GPS, gyro, rate-of-turn indicator and rudder sensor
 * would send them to a plotter: GPRMC, GPGGA, GPVTG (GPS), HEHDT (gyro), TIROT (turn indicator),
 * IIRSA (integrated instrumentation, rudder angle). Field layouts per NMEA 0183 v2.3 / v3.
 */
import type { ShipSnapshot } from '../../sim/ship';
import { frameSentence } from './checksum';
import { cogDegOf, sogKnOf } from '../../sim/overGround';
import { nmeaDate, nmeaTime } from './utcTime';
import { degPerSToDegPerMin, knToKmh } from '../../units/units';

/** `ddmm.mmmmm,N` / `dddmm.mmmmm,E`: degrees and minutes with 5 decimals (≈ 2 cm), rounded once. */
function angleField(deg: number, degDigits: 2 | 3, pos: string, neg: string): string {
  const hundredThousandthsOfMinute = Math.round(Math.abs(deg) * 60 * 1e5);
  const whole = Math.floor(hundredThousandthsOfMinute / 6e6);
  const minutes = (hundredThousandthsOfMinute - whole * 6e6) / 1e5;
  const mm = minutes.toFixed(5).padStart(8, '0');
  return `${String(whole).padStart(degDigits, '0')}${mm},${deg < 0 ? neg : pos}`;
}

export const latField = (latDeg: number): string => angleField(latDeg, 2, 'N', 'S');
export const lngField = (lngDeg: number): string => angleField(lngDeg, 3, 'E', 'W');

/** An angle in [0, 360) with one decimal, never "360.0" after rounding. */
function bearing1(deg: number): string {
  const r = Math.round(deg * 10) / 10;
  return (r >= 360 ? r - 360 : r).toFixed(1);
}

/** GPRMC: time, status A, position, SOG kn, COG true, date, no variation, mode A (autonomous). */
export function rmc(s: ShipSnapshot, utcMs: number): string {
  return frameSentence(
    `GPRMC,${nmeaTime(utcMs)},A,${latField(s.latDeg)},${lngField(s.lngDeg)},` +
      `${sogKnOf(s).toFixed(2)},${bearing1(cogDegOf(s))},${nmeaDate(utcMs)},,,A`,
  );
}

/** GPGGA: GPS fix (quality 1), 10 satellites, HDOP 0.9, antenna height 0 m, geoid separation 0 m. */
export function gga(s: ShipSnapshot, utcMs: number): string {
  return frameSentence(
    `GPGGA,${nmeaTime(utcMs)},${latField(s.latDeg)},${lngField(s.lngDeg)},1,10,0.9,0.0,M,0.0,M,,`,
  );
}

/** GPVTG: course true (magnetic left empty: no variation model), speed in knots and km/h, mode A. */
export function vtg(s: ShipSnapshot): string {
  return frameSentence(
    `GPVTG,${bearing1(cogDegOf(s))},T,,M,${sogKnOf(s).toFixed(2)},N,` +
      `${knToKmh(sogKnOf(s)).toFixed(2)},K,A`,
  );
}

/** HEHDT: true heading from the gyro. */
export function hdt(s: ShipSnapshot): string {
  return frameSentence(`HEHDT,${bearing1(s.headingDeg)},T`);
}

/** TIROT: rate of turn in °/min, negative = bow turning to port; status A. */
export function rot(s: ShipSnapshot): string {
  return frameSentence(`TIROT,${degPerSToDegPerMin(s.rotDegPerS).toFixed(1)},A`);
}

/** IIRSA: starboard (single) rudder sensor in degrees, negative = port rudder; port sensor empty. */
export function rsa(s: ShipSnapshot): string {
  return frameSentence(`IIRSA,${s.rudderDeg.toFixed(1)},A,,V`);
}

/** The own ship's full set, in the order a plotter's multiplexer would usually pass them. */
export function ownShipSentences(s: ShipSnapshot, utcMs: number): string[] {
  return [rmc(s, utcMs), gga(s, utcMs), vtg(s), hdt(s), rot(s), rsa(s)];
}
