/** The page's own-ship autopilot (src/app/autopilot/ownAutopilot.ts): engage on the present heading, a route, release, status. */
import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import {
  engageOwnAutopilot,
  ownAutopilotStatus,
  releaseOwnAutopilot,
} from '../../../../src/app/autopilot/ownAutopilot';
import { vlccSpec } from '../../helpers';

function turningWorld(): World {
  const w = new World({ dtS: 0.05 });
  w.addShip(vlccSpec({ commands: [{ atS: 0, deg: 20 }] }));
  w.addShip(vlccSpec({ commands: [{ atS: 0, deg: 20 }] }));
  w.steps(Math.round(120 / w.dtS));
  return w;
}

describe('own-ship autopilot', () => {
  it('heading hold engages on the present heading of each own ship and stops the turn', () => {
    const w = turningWorld();
    const at = w.shipSnapshot(0).headingDeg;
    engageOwnAutopilot(w, [0, 1], { mode: 'heading' });
    const s = ownAutopilotStatus(w, 0)!;
    expect(s.mode).toBe('heading');
    expect(s.targetDeg).toBeCloseTo(at, 9);
    w.steps(Math.round(900 / w.dtS));
    for (const i of [0, 1]) {
      expect(Math.abs(w.shipSnapshot(i).headingDeg - at)).toBeLessThan(1.5);
      expect(Math.abs(w.shipSnapshot(i).rotDegPerS)).toBeLessThan(0.01);
    }
    releaseOwnAutopilot(w, [0, 1]);
    expect(ownAutopilotStatus(w, 0)).toBeNull();
    expect(w.autopilot(1)).toBeNull();
  });

  it('a route reports its waypoint and cross-track; an empty route is refused', () => {
    const w = new World({ dtS: 0.05 });
    w.addShip(vlccSpec({ commands: [] }));
    expect(() => engageOwnAutopilot(w, [0], { mode: 'route', waypoints: [] })).toThrow(/waypoint/);
    engageOwnAutopilot(w, [0], {
      mode: 'route',
      waypoints: [
        { lat: 22.25, lng: 91.8 },
        { lat: 22.25, lng: 91.85 },
      ],
    });
    w.steps(20);
    const s = ownAutopilotStatus(w, 0)!;
    expect(s).toMatchObject({ mode: 'route', toWaypoint: 1, waypointCount: 2 });
    expect(Math.abs(s.crossTrackM!)).toBeLessThan(1);
    expect(s.targetDeg < 1 || s.targetDeg > 359).toBe(true);
  });
});
