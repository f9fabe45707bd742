/**
 * The run's one event stream: the emitter itself (order, unsubscribe, a throwing listener), and
 * the Controller firing it through the real SimLoop — runStarted with a new id on every Start,
 * frames carrying that id, runEnded on Reset and on a Start over a run, and no frame after runEnded.
 */
import { describe, expect, it } from 'vitest';
import { manualAnimationFrames } from '../../helpers';
import { Evented } from '../../../../src/app/run/evented';
import { Controller } from '../../../../src/app/run/controller';
import type { RunEventMap } from '../../../../src/app/run/runEvents';
import type { FieldValues } from '../../../../src/app/form/formValues';
import { nullMapView } from '../../../../src/map/nullMapView';
import { FIELD_DEFS } from '../../../../src/ui/form/fieldDefs';

const { frame } = manualAnimationFrames();
const form = Object.fromEntries(FIELD_DEFS.map((d) => [d.id, d.defaultValue])) as unknown as FieldValues;

describe('Evented', () => {
  it('tells listeners in subscription order; off and the returned function unsubscribe', () => {
    const e = new Evented<{ a: { n: number }; b: { s: string } }>();
    const heard: string[] = [];
    const first = (p: { n: number }) => heard.push(`first ${p.n}`);
    e.on('a', first);
    const offSecond = e.on('a', (p) => heard.push(`second ${p.n}`));
    e.on('b', (p) => heard.push(`b ${p.s}`));
    e.fire('a', { n: 1 });
    e.fire('b', { s: 'x' });
    offSecond();
    e.fire('a', { n: 2 });
    e.off('a', first);
    e.fire('a', { n: 3 });
    expect(heard).toEqual(['first 1', 'second 1', 'b x', 'first 2']);
    expect(e.listenerCount('a')).toBe(0);
  });

  it('a listener that throws does not keep the others from the event; the error comes out after', () => {
    const e = new Evented<{ a: null }>();
    const heard: number[] = [];
    e.on('a', () => {
      throw new Error('view failed');
    });
    e.on('a', () => heard.push(2));
    expect(() => e.fire('a', null)).toThrow('view failed');
    expect(heard).toEqual([2]);
  });

  it('a listener subscribed during a fire hears the next fire, not this one', () => {
    const e = new Evented<{ a: number }>();
    const heard: string[] = [];
    e.on('a', (n) => {
      heard.push(`outer ${n}`);
      if (n === 1) e.on('a', (m) => heard.push(`inner ${m}`));
    });
    e.fire('a', 1);
    e.fire('a', 2);
    expect(heard).toEqual(['outer 1', 'outer 2', 'inner 2']);
  });
});

function page() {
  const c = new Controller({
    map: () => nullMapView,
    notify() {},
    queueChanged() {},
    follow() {},
    timeScaleChanged() {},
    mapSize: () => ({ widthPx: 600, heightPx: 500 }),
  });
  /** Every run event but the per-turn ticks, as `type runId` (frames also their step count). */
  const log: string[] = [];
  const on = <K extends keyof RunEventMap>(type: K, say: (p: RunEventMap[K]) => string) =>
    c.events.on(type, (p) => log.push(say(p)));
  on('runStarted', (p) => `runStarted ${p.runId}`);
  on('frame', (p) => `frame ${p.runId} step ${p.frame.stepCount}${p.restarted ? ' restarted' : ''}`);
  on('runEnded', (p) => `runEnded ${p.runId}`);
  on('state', (p) => `state ${p.state}`);
  return { c, log };
}

describe('the controller’s run events', () => {
  it('Start, frames, Reset, Start: a new run id each time, runEnded on Reset, no frame after it', () => {
    const { c, log } = page();
    c.setTimeScale(50); // 1 ms of wall time = one 0.05 s step
    frame(0);
    expect(c.runId).toBe(0);
    expect(c.start(form)).toBe(true);
    const first = c.runId;
    frame(2);
    frame(3);
    c.reset();
    frame(5);
    frame(6);
    expect(c.runId).toBe(0);
    expect(c.start(form)).toBe(true);
    const second = c.runId;
    frame(8);
    expect(second).not.toBe(first);
    expect(log).toEqual([
      `runStarted ${first}`,
      'state running',
      `frame ${first} step 0 restarted`,
      `frame ${first} step 2`,
      `frame ${first} step 3`,
      `runEnded ${first}`,
      'state idle',
      `runStarted ${second}`,
      'state running',
      `frame ${second} step 0 restarted`,
      `frame ${second} step 2`,
    ]);
  });

  it('a Start over a running run (a replay, a restore) ends it first; a jump restarts the history, same run', () => {
    const { c, log } = page();
    c.setTimeScale(50);
    frame(0);
    c.start(form);
    const first = c.runId;
    frame(1);
    const recorded = c.recorded()!;
    c.startScenario(recorded.scenario, 4, true);
    const second = c.runId;
    frame(3); // paused: no steps, no frame
    c.rewind((w) => w.step());
    expect(log).toEqual([
      `runStarted ${first}`,
      'state running',
      `frame ${first} step 0 restarted`,
      `frame ${first} step 1`,
      `runEnded ${first}`,
      'state idle',
      `runStarted ${second}`,
      // The restore's fast-forward: 1 s chunks (here one of 4 steps), the history of the trail and graphs.
      `frame ${second} step 4 restarted`,
      'state paused',
      `frame ${second} step 4`,
      `frame ${second} step 5 restarted`,
    ]);
  });
});
