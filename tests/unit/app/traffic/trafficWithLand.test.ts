import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { trafficWithLand } from '../../../../src/app/traffic/trafficWithLand';
import { ShipQueue } from '../../../../src/app/run/shipQueue';
import { loadScenario } from '../../../../src/io/scenario';
import { scenarioShips } from '../../../../src/io/trafficScenario';
import { landIndex10m } from '../../../../src/cli/landIndexNode';

// Generate traffic's default area (Singapore, Batam in it): some start on land without the coastline
const example = JSON.parse(readFileSync('examples/singapore-strait-traffic.json', 'utf8'));
const area = { south: 1.1, west: 103.6, north: 1.4, east: 104.2 };
const s = loadScenario(JSON.stringify({ ...example, traffic: { seed: 1, count: 200, area } }));
const land = landIndex10m();
const withLand = () => scenarioShips(s, land);

/** A queue as a load before the coastline left it, and the list that load put there. */
function loaded() {
  const queue = new ShipQueue();
  queue.replace(scenarioShips(s, null).slice(1));
  return { queue, put: queue.list };
}

describe('traffic generated before the coastline, again with it', () => {
  it('replaces the queue with the CLI ships while it is still what the load put there', () => {
    const { queue, put } = loaded();
    const r = trafficWithLand(queue, put, withLand, null);
    const cli = scenarioShips(s, land);
    expect(r).toEqual({ kind: 'replaced', ships: cli });
    expect(queue.list).toEqual(cli.slice(1));
    expect(queue.list).not.toEqual(put); // the coastline changed some ships
  });

  it('keeps a queue the user changed since (Remove, Add ship)', () => {
    const { queue, put } = loaded();
    queue.remove(0);
    const edited = queue.list;
    expect(trafficWithLand(queue, put, withLand, null)).toEqual({ kind: 'kept' });
    expect(queue.list).toBe(edited);
  });

  it('a run going with that traffic keeps its ships, and is said to be unchecked; another run is left alone', () => {
    const { queue, put } = loaded();
    expect(trafficWithLand(queue, put, withLand, [s.ships[0], ...put.map((x) => ({ ...x }))])).toEqual({
      kind: 'running',
    });
    expect(trafficWithLand(queue, put, withLand, [s.ships[0]])).toEqual({ kind: 'kept' });
    expect(queue.list).toBe(put);
  });
});
