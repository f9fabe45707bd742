/**
 * Natural Earth land (world-atlas TopoJSON) → cut, rewound planar polygons (pure: no DOM, no fetch).
 * Shared by the land worker and the main-thread fallback.
 */
import { feature } from 'topojson-client';
import type { GeometryCollection, Topology } from 'topojson-specification';
import type { MultiPolygon, Polygon } from 'geojson';

import { cutGeometry, type PlanarPolygon } from './antimeridian';

export type LandResolution = '110m' | '50m' | '10m';

/** Decodes world-atlas `land-*.json` (object `land`) and cuts it at the antimeridian. */
export function landPolygons(topology: Topology): PlanarPolygon[] {
  const fc = feature(topology, topology.objects.land as GeometryCollection);
  const out: PlanarPolygon[] = [];
  const features = 'features' in fc ? fc.features : [fc];
  for (const f of features) {
    const g = f.geometry as Polygon | MultiPolygon | null;
    if (!g || (g.type !== 'Polygon' && g.type !== 'MultiPolygon')) continue;
    for (const p of cutGeometry(g)) out.push(p);
  }
  return out;
}
