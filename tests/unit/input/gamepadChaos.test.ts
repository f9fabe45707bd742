/**
 * Gamepad chaos (issue 13.9): connect/disconnect storms, pads that vanish without an event, broken
 * drivers (NaN, ±Infinity, 1e308, missing or non-numeric axes, null buttons), getGamepads() that
 * throws or returns junk, mapping and steering-pad changes in between — through the real command
 * path (GamepadInput → Helm → World). Never a throw; the rudder command and the rudder itself
 * never beyond the ship's limit, and always finite.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import type { SimCommands } from '../../../src/app/run/commands';
import { Helm } from '../../../src/app/run/helm';
import { GamepadInput, type GamepadLike } from '../../../src/input/gamepadInput';
import { STANDARD_MAPPING, type KeyValueStorage } from '../../../src/input/gamepadMapping';
import { buildWorld, loadScenario } from '../../../src/io/scenario';
import { degToRad } from '../../../src/units/units';

const scenario = loadScenario(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

const axisValue = fc.oneof(
  { weight: 6, arbitrary: fc.double({ min: -1, max: 1, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(NaN, Infinity, -Infinity, 1e308, -1e308, 5, -5, -0) },
  { weight: 1, arbitrary: fc.constantFrom(undefined, null, 'x', {}) },
);
const button = fc.oneof(
  fc.record({ pressed: fc.boolean(), value: fc.oneof(fc.double({ min: 0, max: 1 }), fc.constant(NaN)) }),
  fc.constantFrom(null, undefined, {}),
);
const padArb = fc.record({
  id: fc.oneof(
    { weight: 5, arbitrary: fc.constantFrom('pad A (Vendor: 1)', 'wheel B', 'pad A (Vendor: 1)') },
    { weight: 1, arbitrary: fc.constantFrom(undefined, '', 42) },
  ),
  index: fc.oneof(
    { weight: 8, arbitrary: fc.integer({ min: 0, max: 3 }) },
    { weight: 1, arbitrary: fc.constantFrom(NaN, -1, 1.5, undefined) },
  ),
  connected: fc.oneof(
    { weight: 5, arbitrary: fc.constant(true) },
    { weight: 1, arbitrary: fc.constantFrom(false, undefined) },
  ),
  mapping: fc.constantFrom('standard', '', undefined),
  timestamp: fc.double(),
  axes: fc.oneof(
    { weight: 8, arbitrary: fc.array(axisValue, { maxLength: 6 }) },
    { weight: 1, arbitrary: fc.constantFrom(undefined, null) },
  ),
  buttons: fc.oneof(
    { weight: 8, arbitrary: fc.array(button, { minLength: 17, maxLength: 17 }) },
    { weight: 1, arbitrary: fc.constantFrom(undefined, null) },
  ),
});
const listArb = fc.oneof(
  {
    weight: 8,
    arbitrary: fc.array(
      fc.oneof({ weight: 4, arbitrary: padArb }, { weight: 1, arbitrary: fc.constant(null) }),
      { maxLength: 4 },
    ),
  },
  { weight: 1, arbitrary: fc.constantFrom('throws', null, undefined, 'junk') },
);
const opArb = fc.oneof(
  fc.record({ op: fc.constant('list' as const), list: listArb }),
  fc.record({
    op: fc.constantFrom('connect' as const, 'disconnect' as const),
    pad: fc.oneof(padArb, fc.constant(undefined)),
  }),
  fc.record({
    op: fc.constant('poll' as const),
    dtMs: fc.oneof(fc.integer({ min: 0, max: 100 }), fc.constantFrom(-50, 1e9, NaN)),
  }),
  fc.record({
    op: fc.constant('choose' as const),
    index: fc.oneof(fc.integer({ min: -1, max: 4 }), fc.constant(null)),
  }),
  fc.record({
    op: fc.constant('mapping' as const),
    mode: fc.constantFrom('followUp' as const, 'nonFollowUp' as const),
    axis: fc.oneof(fc.integer({ min: 0, max: 7 }), fc.constant(null)),
    invert: fc.boolean(),
  }),
  fc.record({ op: fc.constant('run' as const), steps: fc.integer({ min: 1, max: 40 }) }),
);

describe('gamepad chaos', () => {
  it('storms and broken pads never throw and never put the rudder beyond its limit', () => {
    fc.assert(
      fc.property(fc.array(opArb, { minLength: 1, maxLength: 60 }), fc.boolean(), (ops, running) => {
        const helm = new Helm();
        const world = running ? buildWorld(scenario) : null;
        helm.attach(world, world ? [0] : []);
        const sent: number[] = [];
        const commands: SimCommands = {
          setRudderCommandDeg: (deg, source) => {
            sent.push(deg);
            helm.command(source, degToRad(deg));
          },
          helm: () => helm.view(),
          togglePause: () => {},
          timeScaleUp: () => {},
          timeScaleDown: () => {},
          toggleFollow: () => {},
        };
        const store = new Map<string, string>();
        const storage: KeyValueStorage = {
          getItem: (k) => store.get(k) ?? null,
          setItem: (k, v) => void store.set(k, v),
          removeItem: (k) => void store.delete(k),
        };
        let list: unknown = [];
        const win = new EventTarget();
        const source = {
          getGamepads: () => {
            if (list === 'throws') throw new Error('blocked');
            return list as readonly (GamepadLike | null)[];
          },
        };
        const input = new GamepadInput(win, source, commands, storage).enable();
        let now = 0;
        for (const o of ops) {
          switch (o.op) {
            case 'list':
              list = o.list;
              break;
            case 'connect':
            case 'disconnect': {
              const e = new Event(o.op === 'connect' ? 'gamepadconnected' : 'gamepaddisconnected');
              Object.assign(e, { gamepad: o.pad });
              win.dispatchEvent(e);
              break;
            }
            case 'poll':
              now += o.dtMs;
              input.poll(now);
              break;
            case 'choose':
              input.choose(o.index);
              break;
            case 'mapping': {
              const pad = input.steeringPad();
              if (pad)
                input.setMapping(pad.id, {
                  ...STANDARD_MAPPING,
                  mode: o.mode,
                  rudderAxis: o.axis,
                  invert: o.invert,
                });
              break;
            }
            case 'run':
              world?.steps(o.steps);
              break;
          }
          const view = helm.view();
          expect(Number.isFinite(view.commandDeg)).toBe(true);
          expect(Math.abs(view.commandDeg)).toBeLessThanOrEqual(view.maxDeg + 1e-9);
          if (world) {
            const snap = world.shipSnapshot(0);
            expect(Number.isFinite(snap.rudderDeg)).toBe(true);
            expect(Math.abs(snap.rudderDeg)).toBeLessThanOrEqual(view.maxDeg + 1e-9);
          }
        }
        // Whatever the gamepad sent was a finite number (the helm's clamp is the only limit, and it holds).
        for (const d of sent) expect(Number.isFinite(d)).toBe(true);
      }),
      { numRuns: 500, seed: 9 },
    );
  });
});
