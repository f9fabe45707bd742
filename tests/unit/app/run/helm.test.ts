import { describe, expect, it } from 'vitest';
import { Helm } from '../../../../src/app/run/helm';
import { degToRad, radToDeg } from '../../../../src/units/units';
import { World } from '../../../../src/sim/world/world';
import { vlccSpec } from '../../helpers';

/** Own ship (35°), its ghost with a 20° rudder, and a traffic ship. */
function fleet() {
  const w = new World();
  w.addShip({ ...vlccSpec({ commands: [] }), role: 'own' });
  w.addShip({
    ...vlccSpec({ commands: [] }),
    role: 'own',
    ghostOf: 0,
    rudder: { rateRadPerS: 1, maxRad: degToRad(20) },
  });
  w.addShip({ ...vlccSpec({ commands: [{ atS: 0, deg: -5 }] }), role: 'traffic' });
  return w;
}
const commandDeg = (w: World, i: number) => w.shipSnapshot(i).rudderCommandDeg;
/** A command in degrees as the world gives it back (through radians). */
const rt = (deg: number) => radToDeg(degToRad(deg));

describe('the one command path (Helm)', () => {
  it('sends a command to every own ship, each clamped once by its own limit; traffic sails its schedule', () => {
    const w = fleet();
    const helm = new Helm();
    helm.attach(w, [0, 1]);
    expect(helm.command('keyboard', degToRad(30))).toBe(true);
    expect([commandDeg(w, 0), commandDeg(w, 1)]).toEqual([rt(30), rt(20)]);
    expect(commandDeg(w, 2)).toBeCloseTo(-5, 12);
    helm.command('gamepad', degToRad(-50));
    expect([commandDeg(w, 0), commandDeg(w, 1)]).toEqual([rt(-35), rt(-20)]);
    // The view is read back from the steered ship: its command and its own limit.
    expect(helm.view()).toEqual({ commandDeg: rt(-35), maxDeg: rt(35), heldBy: null });
    expect(w.commandHistory(2)).toHaveLength(1);
  });

  it('a held helm drops the manual sources and lets the holder (and the autopilot) steer', () => {
    const w = fleet();
    const helm = new Helm();
    helm.attach(w, [0, 1]);
    helm.hold('helmsman');
    expect(helm.view().heldBy).toBe('helmsman');
    for (const s of ['keyboard', 'gamepad', 'form'] as const)
      expect(helm.command(s, degToRad(10))).toBe(false);
    expect(commandDeg(w, 0)).toBe(0);
    expect(helm.command('helmsman', degToRad(15))).toBe(true);
    expect(commandDeg(w, 1)).toBe(rt(15));
    helm.release();
    expect(helm.command('form', degToRad(-10))).toBe(true);
    expect(commandDeg(w, 0)).toBe(rt(-10));
  });

  it('before a run keeps the command Start will give, clamped to the form ship’s limit; no own ship, no command', () => {
    const helm = new Helm();
    expect(helm.view().commandDeg).toBe(35);
    helm.command('keyboard', degToRad(-12.5));
    expect(helm.view().commandDeg).toBeCloseTo(-12.5, 12);
    helm.command('keyboard', degToRad(90));
    expect(helm.view()).toEqual({
      commandDeg: radToDeg(degToRad(35)),
      maxDeg: radToDeg(degToRad(35)),
      heldBy: null,
    });
    expect(helm.command('keyboard', Number.NaN)).toBe(false);
    const w = fleet();
    helm.attach(w, []);
    expect(helm.command('keyboard', degToRad(5))).toBe(false);
    expect(commandDeg(w, 0)).toBe(0);
  });
});
