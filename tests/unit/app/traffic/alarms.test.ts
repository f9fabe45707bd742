import { describe, expect, it } from 'vitest';

import { toAlarmEvents } from '../../../../src/app/traffic/alarms';
import type { TrafficEvent } from '../../../../src/sim/traffic/encounters';

describe('alarm events for the page', () => {
  it('name the ships, number the events and keep CPA/TCPA, class and position', () => {
    const events: TrafficEvent[] = [
      {
        tS: 12,
        kind: 'cpa_alarm',
        ship: 0,
        other: 3,
        cpaM: 400,
        tcpaS: 300,
        latDeg: 1.2,
        lngDeg: 103.8,
        encounter: 'head-on',
      },
      {
        tS: 12,
        kind: 'grounding',
        ship: 5,
        other: null,
        cpaM: null,
        tcpaS: null,
        latDeg: 1.3,
        lngDeg: 103.9,
      },
    ];
    const names = ['Own', 'A', 'B', 'C', 'D', 'E'];
    const out = toAlarmEvents(events, (i) => names[i], 7);
    expect(out[0]).toEqual({
      id: 7,
      kind: 'cpa_alarm',
      tS: 12,
      ship: 'Own',
      shipIndex: 0,
      other: 'C',
      otherIndex: 3,
      cpaM: 400,
      tcpaS: 300,
      encounter: 'head-on',
      latDeg: 1.2,
      lngDeg: 103.8,
    });
    expect(out[1]).toEqual({
      id: 8,
      kind: 'grounding',
      tS: 12,
      ship: 'E',
      shipIndex: 5,
      latDeg: 1.3,
      lngDeg: 103.9,
    });
  });
});
