import { describe, expect, it } from 'vitest';

import type { CommandSource, HelmView, SimCommands } from '../../../src/app/run/commands';
import { isFormField } from '../../../src/input/formField';
import { KeyboardInput } from '../../../src/input/keyboard';

class FakeCommands implements SimCommands {
  rudder = 0;
  heldBy: CommandSource | null = null;
  log: string[] = [];
  /** Stands in for the helm: the ship clamps to its limit (35°). */
  setRudderCommandDeg(deg: number, source: CommandSource): void {
    expect(source).toBe('keyboard');
    this.rudder = Math.max(-35, Math.min(35, deg));
    this.log.push(`rudder ${this.rudder}`);
  }
  helm(): HelmView {
    return { commandDeg: this.rudder, maxDeg: 35, heldBy: this.heldBy };
  }
  togglePause(): void {
    this.log.push('pause');
  }
  timeScaleUp(): void {
    this.log.push('faster');
  }
  timeScaleDown(): void {
    this.log.push('slower');
  }
  toggleFollow(): void {
    this.log.push('follow');
  }
}

/** A keydown as Node can make it: a plain Event with KeyboardEvent's fields, dispatched from `from`. */
function key(
  target: EventTarget,
  code: string,
  opts: { shift?: boolean; ctrl?: boolean; repeat?: boolean; from?: object; key?: string } = {},
): Event {
  const e = new Event('keydown', { cancelable: true, bubbles: true });
  Object.assign(e, {
    code,
    key: opts.key,
    shiftKey: opts.shift ?? false,
    ctrlKey: opts.ctrl ?? false,
    altKey: false,
    metaKey: false,
    repeat: opts.repeat ?? false,
  });
  if (opts.from) Object.defineProperty(e, 'target', { value: opts.from });
  target.dispatchEvent(e);
  return e;
}

describe('KeyboardInput', () => {
  it('steps, fine-steps, midships and hard over through SimCommands, and prevents the default', () => {
    const t = new EventTarget();
    const c = new FakeCommands();
    new KeyboardInput(t, c).enable();
    expect(key(t, 'ArrowRight').defaultPrevented).toBe(true);
    expect(c.rudder).toBe(5);
    key(t, 'KeyD');
    expect(c.rudder).toBe(10);
    key(t, 'ArrowLeft', { shift: true });
    expect(c.rudder).toBe(9);
    key(t, 'Digit0');
    expect(c.rudder).toBe(0);
    key(t, 'KeyE');
    expect(c.rudder).toBe(35);
    key(t, 'KeyQ');
    expect(c.rudder).toBe(-35);
  });

  it('while another source holds the helm, rudder keys are inert (no command at all); pause still works', () => {
    const t = new EventTarget();
    const c = new FakeCommands();
    new KeyboardInput(t, c).enable();
    c.heldBy = 'helmsman';
    for (const code of ['ArrowRight', 'KeyE', 'Digit0', 'KeyQ'])
      expect(key(t, code).defaultPrevented).toBe(true);
    key(t, 'Space');
    expect(c.log).toEqual(['pause']);
    c.heldBy = null;
    key(t, 'ArrowRight');
    expect(c.log).toEqual(['pause', 'rudder 5']);
  });

  it('uses the configurable step', () => {
    const t = new EventTarget();
    const c = new FakeCommands();
    const k = new KeyboardInput(t, c, { stepDeg: 2 }).enable();
    key(t, 'ArrowRight');
    k.stepDeg = 10;
    key(t, 'ArrowRight');
    expect(c.rudder).toBe(12);
  });

  it('pause, time scale, follow, help; toggles ignore auto-repeat, steps repeat', () => {
    const t = new EventTarget();
    const c = new FakeCommands();
    let help = 0;
    new KeyboardInput(t, c, { onHelp: () => help++ }).enable();
    key(t, 'Space');
    key(t, 'Space', { repeat: true });
    key(t, 'BracketRight');
    key(t, 'BracketLeft');
    key(t, 'KeyF');
    key(t, 'Slash', { shift: true });
    key(t, 'ArrowRight', { repeat: true });
    expect(c.log).toEqual(['pause', 'faster', 'slower', 'follow', 'rudder 5']);
    expect(help).toBe(1);
    // A German layout types "?" with Shift+ß (code Minus): the character still opens the help.
    key(t, 'Minus', { shift: true, key: '?' });
    expect(help).toBe(2);
    key(t, 'Minus', { shift: true, key: '_' });
    expect(help).toBe(2);
  });

  it('never steers from a form field, and leaves Ctrl shortcuts and unbound keys alone', () => {
    const t = new EventTarget();
    const c = new FakeCommands();
    new KeyboardInput(t, c).enable();
    const fields = [
      { tagName: 'INPUT', type: 'number' },
      { tagName: 'INPUT', type: 'text' },
      { tagName: 'input' },
      { tagName: 'TEXTAREA' },
      { tagName: 'SELECT' },
      { tagName: 'DIV', isContentEditable: true },
    ];
    for (const from of fields) {
      const e = key(t, 'ArrowRight', { from });
      expect(e.defaultPrevented).toBe(false);
    }
    expect(key(t, 'KeyD', { ctrl: true }).defaultPrevented).toBe(false);
    expect(key(t, 'KeyZ').defaultPrevented).toBe(false);
    expect(c.log).toEqual([]);
    // A focused button is not a field: Space pauses (and its click is prevented).
    expect(key(t, 'Space', { from: { tagName: 'BUTTON' } }).defaultPrevented).toBe(true);
    expect(c.log).toEqual(['pause']);
  });

  it('disable() removes the listener, enable() twice adds it once', () => {
    const t = new EventTarget();
    const c = new FakeCommands();
    const k = new KeyboardInput(t, c).enable().enable();
    key(t, 'ArrowRight');
    expect(c.rudder).toBe(5);
    k.disable();
    key(t, 'ArrowRight');
    expect(c.rudder).toBe(5);
  });
});

describe('isFormField', () => {
  it('knows fields from buttons and non-elements', () => {
    expect(isFormField({ tagName: 'INPUT', type: 'checkbox' })).toBe(true);
    expect(isFormField({ tagName: 'INPUT', type: 'button' })).toBe(false);
    expect(isFormField({ tagName: 'BUTTON' })).toBe(false);
    expect(isFormField(null)).toBe(false);
    expect(isFormField('INPUT')).toBe(false);
  });
});

describe('KeyboardInput: engine telegraph keys', () => {
  it('W one notch ahead, S one notch astern, through the one engine path', () => {
    const t = new EventTarget();
    const steps: string[] = [];
    const c = new FakeCommands();
    const commands = Object.assign(c, {
      engineStep: (dir: 1 | -1, source: string) => steps.push(`${source} ${dir}`),
    });
    new KeyboardInput(t, commands).enable();
    expect(key(t, 'KeyS').defaultPrevented).toBe(true);
    key(t, 'KeyW');
    key(t, 'KeyW', { repeat: true }); // one notch per press, not per auto-repeat
    expect(steps).toEqual(['keyboard -1', 'keyboard 1']);
    expect(c.rudder).toBe(0);
    // Typing in a field never moves the telegraph.
    key(t, 'KeyS', { from: { tagName: 'INPUT' } });
    expect(steps).toHaveLength(2);
  });
});
