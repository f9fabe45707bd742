import { describe, expect, it } from 'vitest';
import { frameOfShips } from '../../../src/sim/frame/frameRecord';

import type { Geodesy, LatLngDeg } from '../../../src/geo/geodesy';
import { sphericalGeodesy as geo } from '../../../src/geo/spherical';
import { ShipLayers, type OutlineKind, type ShipDrawer } from '../../../src/map/shipLayers';
import type { TrailOptions, TrailPath } from '../../../src/map/trail';
import type { ShipSnapshot, WorldSnapshot } from '../../../src/sim/ship';

/** A fake provider: each ship's drawn path and outline as plain data, and a log of the calls. */
interface FakeShip {
  readonly index: number;
  readonly trail: TrailPath;
  /** The path as the drawer was told it: copies, patched by the calls. */
  path: LatLngDeg[];
  outline: readonly LatLngDeg[];
  kind: OutlineKind | null;
  removed: boolean;
}

const pointOf = (t: TrailPath, i: number): LatLngDeg => ({ lat: t.latDegAt(i), lng: t.lngDegAt(i) });

function fakeDrawer(initialZoom = 5) {
  const log: string[] = [];
  const centred: LatLngDeg[] = [];
  const state = { zoom: initialZoom };
  const drawer: ShipDrawer<FakeShip> = {
    create: (index, trail) => {
      log.push(`create ${index}`);
      return { index, trail, path: [], outline: [], kind: null, removed: false };
    },
    added: (g) => log.push(`added ${g.index}`),
    appendTrail: (g) => {
      log.push(`append ${g.index}`);
      g.path.push(pointOf(g.trail, g.trail.length - 1));
    },
    moveTrailTail: (g) => {
      log.push(`tail ${g.index}`);
      g.path[g.path.length - 1] = pointOf(g.trail, g.trail.length - 1);
    },
    rebuildTrail: (g) => {
      log.push(`rebuild ${g.index}`);
      g.path = [];
      for (let i = 0; i < g.trail.length; i++) g.path.push(pointOf(g.trail, i));
    },
    setOutline: (g, points) => {
      log.push(`outline ${g.index}`);
      g.outline = points;
    },
    setOutlineKind: (g, kind) => {
      log.push(`kind ${g.index} ${kind}`);
      g.kind = kind;
    },
    remove: (g) => {
      log.push(`remove ${g.index}`);
      g.removed = true;
    },
    zoom: () => state.zoom,
    keepCentred: (p) => {
      log.push('centre');
      centred.push(p);
    },
  };
  return { drawer, log, centred, state };
}

function ship(index: number, p: LatLngDeg, courseDeg: number, headingDeg = courseDeg): ShipSnapshot {
  return {
    index,
    name: `ship ${index}`,
    modelType: 'nomoto',
    tS: 0,
    latDeg: p.lat,
    lngDeg: p.lng,
    northM: 0,
    eastM: 0,
    headingDeg,
    courseDeg,
    rotDegPerS: 0,
    rudderDeg: 0,
    rudderCommandDeg: 0,
    speedKn: 10,
    driftDeg: 0,
    distanceRunM: 0,
    lengthM: 100,
    breadthM: 16,
  };
}

const world = (...ships: ShipSnapshot[]): WorldSnapshot => frameOfShips(ships, 0, 0);

function layersWith(opts: { zoom?: number; trail?: TrailOptions; geodesy?: Geodesy } = {}) {
  const fake = fakeDrawer(opts.zoom);
  const ships: FakeShip[] = [];
  const drawer: ShipDrawer<FakeShip> = {
    ...fake.drawer,
    create: (index, trail) => {
      const g = fake.drawer.create(index, trail);
      ships.push(g);
      return g;
    },
  };
  const layers = new ShipLayers(drawer, {
    geodesy: opts.geodesy,
    trailOptions: opts.trail ? () => opts.trail! : undefined,
  });
  return { layers, ships, ...fake };
}

describe('ShipLayers', () => {
  it('creates a ship once, appends its first points, then moves the tail in place', () => {
    const { layers, ships, log } = layersWith();
    let p = { lat: 10, lng: 20 };
    layers.update(world(ship(0, p, 0)));
    expect(log).toEqual(['create 0', 'added 0', 'append 0', 'outline 0', 'kind 0 symbol']);

    log.length = 0;
    p = geo.computeOffset(p, 10, 0);
    layers.update(world(ship(0, p, 0))); // the moving tail appears
    p = geo.computeOffset(p, 10, 0);
    layers.update(world(ship(0, p, 0))); // and moves
    expect(log).toEqual(['append 0', 'outline 0', 'tail 0', 'outline 0']);

    expect(ships).toHaveLength(1);
    const g = ships[0];
    expect(g.path).toHaveLength(2);
    expect(g.path[1].lat).toBeCloseTo(p.lat, 12);
    expect(g.path[1].lng).toBeCloseTo(p.lng, 12);
    expect(layers.trailVertexCount(0)).toBe(2);
    expect(layers.trailVertexCount(7)).toBe(0);
    // The outline is drawn at the tail: its symbol surrounds the ship's position.
    const lats = g.outline.map((q) => q.lat);
    expect(Math.min(...lats)).toBeLessThan(p.lat);
    expect(Math.max(...lats)).toBeGreaterThan(p.lat);
  });

  it('patches nothing in the trail when the ship has not moved, but redraws the outline', () => {
    const { layers, log } = layersWith();
    const p = { lat: 10, lng: 20 };
    layers.update(world(ship(0, p, 0)));
    log.length = 0;
    layers.update(world(ship(0, p, 0, 30)));
    expect(log).toEqual(['outline 0']);
  });

  it('redraws the whole path after thinning; the drawn path always equals the trail', () => {
    const { layers, ships, log } = layersWith({ trail: { maxVertices: 8 } });
    let p = { lat: -30, lng: 150 };
    let course = 0;
    let rebuilds = 0;
    for (let i = 0; i < 40; i++) {
      layers.update(world(ship(0, p, course)));
      expect(ships[0].path).toHaveLength(layers.trailVertexCount(0));
      rebuilds += log.filter((l) => l === 'rebuild 0').length;
      log.length = 0;
      course = (course + 5) % 360; // every step turns by more than the tolerance: a vertex each
      p = geo.computeOffset(p, 50, course);
    }
    expect(rebuilds).toBeGreaterThan(0);
    expect(layers.trailVertexCount(0)).toBeLessThanOrEqual(8);
    expect(ships[0].path[0]).toEqual({ lat: -30, lng: 150 }); // thinning keeps the first point
  });

  it('removes ships gone from the snapshot, and everything on clear', () => {
    const { layers, ships, log } = layersWith();
    const a = { lat: 1, lng: 2 };
    const b = { lat: 3, lng: 4 };
    layers.update(world(ship(0, a, 0), ship(1, b, 90)));
    expect([...layers.graphics()].map((g) => g.index)).toEqual([0, 1]);

    log.length = 0;
    layers.update(world(ship(1, b, 90)));
    expect(log).toEqual(['outline 1', 'remove 0']);
    expect(ships[0].removed).toBe(true);
    expect(ships[1].removed).toBe(false);
    expect(layers.trailVertexCount(0)).toBe(0);
    expect([...layers.graphics()].map((g) => g.index)).toEqual([1]);

    // A ship that comes back starts a new trail and new drawn objects.
    layers.update(world(ship(0, a, 0), ship(1, b, 90)));
    expect(ships).toHaveLength(3);
    expect(layers.trailVertexCount(0)).toBe(1);
    expect([...layers.graphics()].map((g) => g.index)).toEqual([1, 0]);

    log.length = 0;
    layers.clear();
    expect(log.sort()).toEqual(['remove 0', 'remove 1']);
    expect([...layers.graphics()]).toEqual([]);
    layers.redrawOutlines(); // nothing left to draw
    expect(log).toHaveLength(2);
  });

  it('recentre moves a trail and its outline by 360° to the view after a jump past the antimeridian', () => {
    const { layers, ships, log } = layersWith();
    // A ship sailing east across 180°: its trail keeps a continuous longitude (past 180).
    let p = { lat: 0, lng: 179.99 };
    let last = p;
    for (let k = 0; k < 4; k++) {
      layers.update(world(ship(0, p, 90)));
      last = p;
      p = geo.computeOffset(p, 800, 90);
    }
    const g = ships[0];
    expect(g.path.at(-1)!.lng).toBeGreaterThan(180);
    // The view stays near the trail: nothing moves, nothing is redrawn.
    log.length = 0;
    layers.recentre(179);
    expect(log).toEqual([]);
    // The view jumped to −179.5 (east of the antimeridian, as the traffic canvas draws the ship).
    layers.recentre(-179.5);
    expect(log).toEqual(['rebuild 0', 'outline 0']);
    const tail = g.path.at(-1)!;
    expect(Math.abs(tail.lng - -179.5)).toBeLessThan(180);
    // …at the ship's own position (the snapshot's longitude, east of 180° written as −179.99…).
    expect(last.lng).toBeLessThan(0);
    expect(tail.lng).toBeCloseTo(last.lng, 9);
    // The outline (a symbol a few px wide at zoom 5: under a degree) is redrawn round the moved tail.
    for (const q of g.outline) expect(Math.abs(q.lng - tail.lng)).toBeLessThan(1);
  });

  it('tells the provider when a new ship is registered (it is then the last of the graphics)', () => {
    const fake = fakeDrawer();
    const seen: number[][] = [];
    const layers: ShipLayers<FakeShip> = new ShipLayers({
      ...fake.drawer,
      added: () => seen.push([...layers.graphics()].map((g) => g.index)),
    });
    layers.update(world(ship(4, { lat: 0, lng: 0 }, 0), ship(2, { lat: 1, lng: 1 }, 0)));
    layers.update(world(ship(4, { lat: 0, lng: 0 }, 0), ship(2, { lat: 1, lng: 1 }, 0)));
    expect(seen).toEqual([[4], [4, 2]]);
  });

  it('follows the first ship of the snapshot while on', () => {
    const { layers, centred } = layersWith();
    layers.setFollow(true); // nothing drawn yet: nothing to centre
    expect(centred).toHaveLength(0);

    let p = { lat: 10, lng: 20 };
    const other = { lat: 11, lng: 21 };
    layers.update(world(ship(3, p, 0), ship(0, other, 0)));
    expect(centred).toEqual([p]);

    p = geo.computeOffset(p, 10, 0);
    layers.update(world(ship(3, p, 0), ship(0, other, 0)));
    expect(centred).toHaveLength(2);
    expect(centred[1].lat).toBeCloseTo(p.lat, 12);

    layers.setFollow(false);
    layers.update(world(ship(3, p, 0), ship(0, other, 0)));
    expect(centred).toHaveLength(2);

    layers.setFollow(true); // switching it on centres at once
    expect(centred).toHaveLength(3);

    layers.clear();
    layers.setFollow(true);
    expect(centred).toHaveLength(3);
  });

  it('restyles the outline only when it changes between symbol and hull (on zoom)', () => {
    const { layers, log, state, ships } = layersWith({ zoom: 5 });
    const p = { lat: 10, lng: 20 };
    layers.update(world(ship(0, p, 0)));
    expect(ships[0].kind).toBe('symbol');

    log.length = 0;
    layers.redrawOutlines(); // same zoom: redrawn, not restyled
    expect(log).toEqual(['outline 0']);

    log.length = 0;
    state.zoom = 18; // a 100 m hull is ~170 px long
    layers.redrawOutlines();
    expect(log).toEqual(['outline 0', 'kind 0 hull']);
    expect(ships[0].outline).toHaveLength(5);

    log.length = 0;
    layers.update(world(ship(0, p, 0)));
    expect(log).toEqual(['outline 0']);
  });

  it('uses the given geodesy for the trail and the outline', () => {
    const calls = { offset: 0, distance: 0, heading: 0 };
    const counting: Geodesy = {
      computeOffset(from, d, h) {
        calls.offset++;
        return geo.computeOffset(from, d, h);
      },
      computeDistanceBetween(a, b) {
        calls.distance++;
        return geo.computeDistanceBetween(a, b);
      },
      computeHeading(from, to) {
        calls.heading++;
        return geo.computeHeading(from, to);
      },
    };
    const { layers } = layersWith({ geodesy: counting });
    const p = { lat: 10, lng: 20 };
    layers.update(world(ship(0, p, 0)));
    expect(calls.offset).toBeGreaterThan(0); // the outline's corners
    layers.update(world(ship(0, geo.computeOffset(p, 10, 0), 0)));
    expect(calls.distance).toBeGreaterThan(0); // the trail's decimation
  });
});
