import { describe, expect, it } from 'vitest';

import type { HelmView, SimCommands } from '../../../src/app/run/commands';
import { GamepadInput, type GamepadLike } from '../../../src/input/gamepadInput';
import { UNMAPPED, type KeyValueStorage } from '../../../src/input/gamepadMapping';

class Cmds implements SimCommands {
  rudder = 0;
  pauses = 0;
  setRudderCommandDeg(d: number): void {
    this.rudder = Math.max(-35, Math.min(35, d));
  }
  helm(): HelmView {
    return { commandDeg: this.rudder, maxDeg: 35, heldBy: null };
  }
  togglePause(): void {
    this.pauses++;
  }
  timeScaleUp(): void {}
  timeScaleDown(): void {}
  toggleFollow(): void {}
}

const mem = (): KeyValueStorage => {
  const m = new Map<string, string>();
  return {
    getItem: (k) => m.get(k) ?? null,
    setItem: (k, v) => void m.set(k, v),
    removeItem: (k) => void m.delete(k),
  };
};

function pad(index: number, id: string, mapping: string, axes: number[]): GamepadLike & { axes: number[] } {
  return { index, id, mapping, connected: true, timestamp: 0, axes, buttons: [{ pressed: false, value: 0 }] };
}

const G29 = 'G29 Driving Force Racing Wheel (Vendor: 046d Product: c24f)';

describe('GamepadInput', () => {
  it('a standard pad steers in follow-up; unplugged the command is held and reported; back it steers', () => {
    const pads: (GamepadLike | null)[] = [pad(0, 'Pad (STANDARD GAMEPAD)', 'standard', [0.5, 0, 0, 0])];
    const c = new Cmds();
    const log: string[] = [];
    const g = new GamepadInput(new EventTarget(), { getGamepads: () => pads }, c, mem(), {
      onDisconnect: (id, held) => log.push(`lost ${id} ${held}`),
      onReconnect: (id) => log.push(`back ${id}`),
    }).enable();
    g.poll(0);
    expect(g.list().map((p) => p.id)).toEqual(['Pad (STANDARD GAMEPAD)']);
    expect(c.rudder).toBeCloseTo(35 * ((0.5 - 0.08) / 0.92), 1);
    const held = c.rudder;
    pads.length = 0;
    g.poll(16);
    expect(g.isHolding).toBe(true);
    expect(c.rudder).toBe(held);
    expect(log).toEqual([`lost Pad (STANDARD GAMEPAD) ${held}`]);
    c.setRudderCommandDeg(-5); // keyboard still steers
    g.poll(32);
    expect(c.rudder).toBe(-5);
    pads.push(pad(1, 'Pad (STANDARD GAMEPAD)', 'standard', [0, 0, 0, 0]));
    g.poll(48);
    expect(g.isHolding).toBe(false);
    expect(log[1]).toBe('back Pad (STANDARD GAMEPAD)');
    expect(c.rudder).toBe(0);
  });

  it('notices connect/disconnect events, an unmapped wheel does not steer until mapped, and the user picks the pad', () => {
    const wheel = pad(0, G29, '', [0.06, 1, -1]);
    const stick = pad(1, 'Stick (STANDARD GAMEPAD)', 'standard', [0, 0]);
    const pads: (GamepadLike | null)[] = [wheel, stick];
    const win = new EventTarget();
    const c = new Cmds();
    const storage = mem();
    const g = new GamepadInput(win, { getGamepads: () => pads }, c, storage).enable();
    win.dispatchEvent(Object.assign(new Event('gamepadconnected'), { gamepad: wheel }));
    expect(g.steeringPad()?.id).toBe(G29);
    wheel.axes[0] = 1;
    g.poll(0);
    expect(c.rudder).toBe(0); // unmapped
    g.setMapping(G29, {
      ...UNMAPPED,
      rudderAxis: 0,
      calibration: { left: -0.88, centre: 0.06, right: 1 },
      deadZone: 0,
    });
    g.poll(16);
    expect(c.rudder).toBe(35);
    g.choose(1);
    stick.axes[0] = -1;
    g.poll(32);
    expect(c.rudder).toBe(-35);
    // the choice is remembered for the next visit
    const again = new GamepadInput(win, { getGamepads: () => pads }, new Cmds(), storage);
    again.poll(0);
    expect(again.steeringPad()?.index).toBe(1);
    expect(again.mappingFor(G29).rudderAxis).toBe(0);
  });

  it('does not steer while suspended (mapping in progress)', () => {
    const pads = [pad(0, 'P', 'standard', [1, 0])];
    const c = new Cmds();
    const g = new GamepadInput(new EventTarget(), { getGamepads: () => pads }, c, mem());
    g.suspend(true);
    g.poll(0);
    expect(c.rudder).toBe(0);
    g.suspend(false);
    g.poll(16);
    expect(c.rudder).toBe(35);
  });
});
