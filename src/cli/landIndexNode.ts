/**
 * Node side of the grounding checks: the bundled Natural Earth land at the finest level the offline
 * map has (world-atlas land-10m, from node_modules — no network), decoded and cut at the
 * antimeridian exactly as the page does (geo/coastline/landTopology.ts), then indexed
 * (sim/traffic/landIndex.ts). Built once per process (~1 s) and cached.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Topology } from 'topojson-specification';

import type { PlanarPolygon } from '../geo/coastline/antimeridian';
import { landPolygons } from '../geo/coastline/landTopology';
import { LandIndex } from '../sim/traffic/landIndex';

let cached: LandIndex | null = null;
let polygons: PlanarPolygon[] | null = null;

/** The land-10m polygons, degrees (cached). */
export function land10mPolygons(): PlanarPolygon[] {
  if (!polygons) {
    const file = createRequire(import.meta.url).resolve('world-atlas/land-10m.json');
    const topology = JSON.parse(readFileSync(file, 'utf8')) as Topology;
    polygons = landPolygons(topology);
  }
  return polygons;
}

/** The land-10m index (cached). */
export function landIndex10m(): LandIndex {
  if (!cached) cached = new LandIndex(land10mPolygons());
  return cached;
}
