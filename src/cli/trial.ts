/**
 * Standard manoeuvring trials from the command line, same sim/ code as the page:
 *
 *   npm run -s trial -- SCENARIO.json --turning 35        (negative = port)
 *   npm run -s trial -- SCENARIO.json --zigzag 20/20      (-20/20 = first rudder to port)
 *   npm run -s trial -- SCENARIO.json --stopping          (crash stop: Full Ahead → Full Astern)
 *   options: --ship NAME|INDEX (default the first ship), --dt S (default the scenario's dtS),
 *            --until DEG (turning: heading change to run to, default 720),
 *            --identify (also fit Nomoto K′/T′ to the trial's record)
 *
 * The scenario's environment (current, wind) acts in every trial: a drifted turning circle,
 * zig-zag or stopping trial, measured over the ground.
 * Prints one JSON object (SI units, names carry them; IMO MSC.137(76) checks with pass/fail).
 * The ship's own rudder schedule is ignored: the automatic helmsman steers. Errors go to stderr
 * with exit code 2.
 */
import { toShipSpec, toWorldEnvironment, validateScenario, type Scenario } from '../io/scenario';
import { identifyKT } from '../sim/models/identify';
import { runStoppingTrial, runTurningTrial, runZigzagTrial, type MutableTrack } from '../sim/trials/index';
import { mpsToKn } from '../units/units';
import { UsageError, numberFlag, parseArgs } from './args';
import { readScenarioFile, runCli } from './cliCommon';
import { MAX_DT_S, MIN_DT_S } from '../io/scenarioLimits';

const USAGE =
  'usage: npm run -s trial -- SCENARIO.json (--turning DEG | --zigzag DEG/DEG | --stopping) [--ship NAME|INDEX] [--dt S] [--until DEG] [--identify]';

function pickShip(scenario: Scenario, sel: string | undefined): number {
  if (sel === undefined) return 0;
  const byName = scenario.ships.findIndex((s) => s.name === sel);
  if (byName >= 0) return byName;
  const i = Number(sel);
  if (Number.isInteger(i) && i >= 0 && i < scenario.ships.length) return i;
  throw new UsageError(
    `--ship: no ship named or numbered ${sel} (ships: ${scenario.ships.map((s) => s.name).join(', ')})`,
  );
}

function parseZigzag(v: string): { rudderDeg: number; switchDeg: number; firstSide: 1 | -1 } {
  const m = /^(-?)(\d+(?:\.\d+)?)\/(\d+(?:\.\d+)?)$/.exec(v.trim());
  if (!m) throw new UsageError(`--zigzag: expected RUDDER/HEADING in degrees, e.g. 20/20 (got ${v})`);
  const rudderDeg = Number(m[2]);
  const switchDeg = Number(m[3]);
  if (!(rudderDeg > 0) || !(switchDeg > 0))
    throw new UsageError(`--zigzag: both angles must be > 0 (got ${v})`);
  return { rudderDeg, switchDeg, firstSide: m[1] === '-' ? -1 : 1 };
}

function identifyFrom(track: MutableTrack, lengthM: number, speedMps: number) {
  const { fitted: _fitted, ...fit } = identifyKT({
    tS: track.tS,
    rudderRad: track.rudderRad,
    headingRad: track.headingRad,
    lengthM,
    speedMps,
  });
  return fit;
}

function main(argv: readonly string[]): number {
  return runCli('trial', USAGE, () => {
    const args = parseArgs(
      argv,
      ['turning', 'zigzag', 'ship', 'dt', 'until'],
      ['identify', 'help', 'stopping'],
    );
    if (args.flags.has('help')) {
      process.stdout.write(USAGE + '\n');
      return 0;
    }
    if (args.positional.length !== 1) throw new UsageError('give exactly one scenario file');
    const turning = numberFlag(args, 'turning');
    const zz = args.flags.get('zigzag');
    const stopping = args.flags.has('stopping');
    if ([turning !== undefined, zz !== undefined, stopping].filter(Boolean).length !== 1)
      throw new UsageError('give exactly one of --turning, --zigzag or --stopping');
    if (turning !== undefined && turning === 0)
      throw new UsageError('--turning: rudder angle must be non-zero');

    const scenario = readScenarioFile(args.positional[0]);
    const idx = pickShip(scenario, args.flags.get('ship') as string | undefined);
    const ship = scenario.ships[idx];
    const spec = toShipSpec(ship, `ships[${idx}]`);
    const dtS = numberFlag(args, 'dt') ?? scenario.dtS;
    const environment = toWorldEnvironment(scenario); // current and wind, if the scenario has them
    if (!(dtS >= MIN_DT_S && dtS <= MAX_DT_S))
      throw new UsageError(`--dt: must be in [${MIN_DT_S}, ${MAX_DT_S}] s (got ${dtS})`);
    if (dtS !== scenario.dtS) {
      // The step rules at the trial's step; a trial has no run duration and no encounter checks.
      const { durationS: _run, encounters: _checks, ...ships } = scenario;
      validateScenario({ ...ships, dtS });
    }
    const speedMps = spec.model.speedMps(initialState(spec));
    const head = {
      scenario: scenario.name ?? null,
      ship: ship.name,
      model: ship.model,
      lengthM: spec.lengthM,
      breadthM: spec.breadthM,
      approachSpeedMps: speedMps,
      approachSpeedKn: mpsToKn(speedMps),
      rudderRateDegPerS: ship.rudder.rateDegPerS,
      maxRudderDeg: ship.rudder.maxDeg,
      dtS,
    };
    let out: Record<string, unknown>;
    let track: MutableTrack;
    if (turning !== undefined) {
      if (Math.abs(turning) > ship.rudder.maxDeg)
        throw new UsageError(
          `--turning: ${turning}° is beyond this ship's maximum rudder angle of ${ship.rudder.maxDeg}°`,
        );
      const until = numberFlag(args, 'until') ?? 720;
      if (!(until >= 180)) throw new UsageError(`--until: must be ≥ 180° (got ${until})`);
      const r = runTurningTrial(spec, { rudderDeg: turning, dtS, untilHeadingChangeDeg: until, environment });
      out = { ...head, ...r.metrics, durationS: r.track.tS[r.track.tS.length - 1] };
      track = r.track;
    } else if (stopping) {
      let r;
      try {
        r = runStoppingTrial(spec, { dtS, environment });
      } catch (e) {
        if (e instanceof RangeError) throw new UsageError(`--stopping: ${e.message} (ship ${ship.name})`);
        throw e;
      }
      out = { ...head, ...r.metrics, durationS: r.track.tS[r.track.tS.length - 1] };
      track = r.track;
    } else {
      const z = parseZigzag(zz as string);
      const r = runZigzagTrial(spec, { ...z, dtS, environment });
      out = { ...head, ...r.metrics, durationS: r.track.tS[r.track.tS.length - 1] };
      track = r.track;
    }
    if (args.flags.has('identify')) out.identify = identifyFrom(track, spec.lengthM, speedMps);
    process.stdout.write(JSON.stringify(out, null, 2) + '\n');
    return 0;
  });
}

function initialState(spec: ReturnType<typeof toShipSpec>): Float64Array {
  const y = new Float64Array(spec.model.stateSize);
  spec.model.initState(y, spec.start.headingRad);
  return y;
}

process.exitCode = main(process.argv.slice(2));
