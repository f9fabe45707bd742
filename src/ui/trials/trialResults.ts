/**
 * A finished trial as the Trials panel shows it (pure: no DOM, unit-tested in Node): the results
 * table's rows in display units (m and L, s, °, kn, %) with the IMO MSC.137(76) limit and pass/fail
 * beside the quantity it limits. (The map markers are the app's: app/trials/trialMap.ts.)
 */
import type { LiveTrialResult } from '../../app/trials/liveTrial';
import type { ImoCheck, StoppingMetrics, TurningMetrics, ZigzagMetrics } from '../../sim/trials/index';
import { mpsToKn } from '../../units/units';

export interface ResultRow {
  readonly quantity: string;
  readonly value: string;
  /** The IMO limit, as text ("≤ 1440 m (4.5 L)"), or "" where none applies. */
  readonly limit: string;
  /** IMO result: true pass, false fail, null no criterion. */
  readonly pass: boolean | null;
  /** The criterion's name in MSC.137(76) (tooltip), or "". */
  readonly criterion: string;
}

const NA = '—';

function metres(m: number | null, L: number): string {
  return m === null ? `${NA} (not reached)` : `${m.toFixed(0)} m (${(m / L).toFixed(2)} L)`;
}
const seconds = (s: number | null) => (s === null ? `${NA} (not reached)` : `${s.toFixed(1)} s`);
const degrees = (d: number | null, digits = 2) =>
  d === null ? `${NA} (not reached)` : `${d.toFixed(digits)}°`;
const knots = (mps: number | null) => (mps === null ? NA : `${mpsToKn(mps).toFixed(2)} kn`);

function limitText(c: ImoCheck, L: number): string {
  if (c.unit === 'm') return `≤ ${c.limit.toFixed(0)} m (${Number((c.limit / L).toFixed(2))} L)`;
  return `≤ ${Number(c.limit.toFixed(2))}°`;
}

function row(quantity: string, value: string, check?: ImoCheck, L = 1): ResultRow {
  return {
    quantity,
    value,
    limit: check ? limitText(check, L) : '',
    pass: check ? check.pass : null,
    criterion: check ? check.criterion : '',
  };
}

export function turningRows(m: TurningMetrics): ResultRow[] {
  const L = m.lengthM;
  const adv = m.imo.find((c) => c.criterion.includes('advance'));
  const td = m.imo.find((c) => c.criterion.includes('tactical diameter'));
  return [
    row('Rudder angle', m.rudderDeg === null ? NA : `${Math.abs(m.rudderDeg)}° ${m.side}`),
    row('Approach speed', knots(m.approachSpeedMps)),
    row('Advance (at 90°)', metres(m.advanceM, L), adv, L),
    row('Transfer (at 90°)', metres(m.transferM, L)),
    row('Tactical diameter (at 180°)', metres(m.tacticalDiameterM, L), td, L),
    row('Steady turning diameter', metres(m.steadyTurningDiameterM, L)),
    row('Time to 90° heading change', seconds(m.timeTo90DegS)),
    row('Time to 180° heading change', seconds(m.timeTo180DegS)),
    row('Steady speed', knots(m.steadySpeedMps)),
    row('Speed loss in the turn', m.speedLossPct === null ? NA : `${m.speedLossPct.toFixed(1)} %`),
    row('Steady rate of turn', m.steadyRotDegPerS === null ? NA : `${m.steadyRotDegPerS.toFixed(3)} °/s`),
    row('Steady drift angle', degrees(m.steadyDriftDeg, 1)),
    row('Heading change run', `${m.headingChangeDeg.toFixed(1)}°`),
  ];
}

export function zigzagRows(m: ZigzagMetrics): ResultRow[] {
  const L = m.lengthM;
  const dist = m.imo.find((c) => c.criterion.includes('distance run'));
  const first = m.imo.find((c) => c.criterion.includes('first overshoot'));
  const second = m.imo.find((c) => c.criterion.includes('second overshoot'));
  return [
    row('Zig-zag', `${m.rudderDeg}°/${m.switchDeg}°, first rudder to ${m.firstSide}`),
    row('Approach speed', knots(m.approachSpeedMps)),
    row('L/V', `${m.lOverVS.toFixed(1)} s`),
    row('Time to first heading switch', seconds(m.timeToFirstSwitchS)),
    row('Distance run to first switch', metres(m.distanceAtFirstSwitchM, L), dist, L),
    row('Time to check yaw', seconds(m.timeToCheckYawS)),
    row('First overshoot angle', degrees(m.firstOvershootDeg), first, L),
    row('Second overshoot angle', degrees(m.secondOvershootDeg), second, L),
    row('Period', seconds(m.periodS)),
  ];
}

export function stoppingRows(m: StoppingMetrics): ResultRow[] {
  const L = m.lengthM;
  const reach = m.imo.find((c) => c.criterion.includes('track reach'));
  return [
    row('Engine', 'Full Ahead → Full Astern, rudder midships'),
    row('Approach speed', knots(m.approachSpeedMps)),
    row('Track reach', metres(m.trackReachM, L), reach, L),
    row('Head reach', metres(m.headReachM, L)),
    row('Lateral deviation (starboard +)', metres(m.lateralDeviationM, L)),
    row('Time to dead in water', seconds(m.timeToDeadInWaterS)),
    row('Heading change', degrees(m.headingChangeDeg, 1)),
  ];
}

export function resultRows(r: LiveTrialResult): ResultRow[] {
  const m = r.metrics;
  if (m.trial === 'turning') return turningRows(m);
  if (m.trial === 'stopping') return stoppingRows(m);
  return zigzagRows(m);
}

/** "All 2 IMO MSC.137(76) criteria pass" / "1 of 3 … fail" / no criteria for this trial. */
export function imoSummary(checks: readonly ImoCheck[]): string {
  if (checks.length === 0)
    return 'IMO MSC.137(76) sets no limits for this trial (only 10°/10° and 20°/20° zig-zags, and the turning circle at maximum rudder).';
  const failed = checks.filter((c) => !c.pass).length;
  return failed === 0
    ? `IMO MSC.137(76): all ${checks.length} criteria pass.`
    : `IMO MSC.137(76): ${failed} of ${checks.length} criteria fail.`;
}
