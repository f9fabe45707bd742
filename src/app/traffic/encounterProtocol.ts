/**
 * Messages between the page and its encounter worker (encounterWorker.ts, encounterClient.ts).
 * Kinematics travel as transferred typed arrays (one set, handed back with each answer: no copy,
 * no per-ship objects); never more than one check is in flight.
 */
import type { EncounterSettings, TrafficEvent } from '../../sim/traffic/encounters';
import type { ScenarioShip } from '../../io/scenario';
import type { LandIndexParts } from '../../sim/traffic/landIndex';

/** The columns of ShipKinematics (sim/traffic/kinematics.ts), in one transferable bundle. */
export interface KinematicsBuffers {
  latRad: Float64Array<ArrayBuffer>;
  lngRad: Float64Array<ArrayBuffer>;
  vNorth: Float64Array<ArrayBuffer>;
  vEast: Float64Array<ArrayBuffer>;
  headingRad: Float64Array<ArrayBuffer>;
  lengthM: Float64Array<ArrayBuffer>;
  breadthM: Float64Array<ArrayBuffer>;
  own: Uint8Array<ArrayBuffer>;
}

export type ToWorker =
  /** Start building the land index from this land TopoJSON (the finest the offline map has). */
  | { readonly type: 'land'; readonly url: string }
  /** A new run (or the preview before Start): a fresh monitor with these thresholds. */
  | { readonly type: 'run'; readonly runId: number; readonly settings: Partial<EncounterSettings> }
  /** One check at simulated time tS of `count` ships. */
  | {
      readonly type: 'check';
      readonly runId: number;
      readonly tS: number;
      readonly count: number;
      readonly kin: KinematicsBuffers;
    }
  /** Which of these ships start on land? (answered once the land index is ready, or failed) */
  | {
      readonly type: 'startsOnLand';
      readonly queryId: number;
      readonly ships: readonly ScenarioShip[];
      readonly fileShips: number;
    };

export type FromWorker =
  | {
      readonly type: 'checked';
      readonly runId: number;
      readonly tS: number;
      readonly count: number;
      readonly kin: KinematicsBuffers;
      readonly nearestCpaM: Float64Array;
      readonly nearestTcpaS: Float64Array;
      readonly nearestOther: Int32Array;
      readonly events: TrafficEvent[];
      /** Further cpa_alarm events of this check not sent (too many to list: dense traffic). */
      readonly moreAlarms: number;
      /** Worker time of this check, ms. */
      readonly checkMs: number;
    }
  | {
      readonly type: 'landReady';
      readonly ok: boolean;
      readonly error?: string;
      readonly edges: number;
      readonly buildMs: number;
      /** A copy of the index for the page (traffic generated on water, as the CLI; instant land checks). */
      readonly parts?: LandIndexParts;
    }
  /** null: no land index (it failed to load): the starts could not be checked. */
  | { readonly type: 'onLand'; readonly queryId: number; readonly issues: string[] | null }
  | { readonly type: 'failed'; readonly runId: number; readonly error: string };

/** The buffers to transfer with a bundle. */
export function buffersOf(k: KinematicsBuffers): ArrayBuffer[] {
  return [k.latRad, k.lngRad, k.vNorth, k.vEast, k.headingRad, k.lengthM, k.breadthM, k.own].map(
    (a) => a.buffer as ArrayBuffer,
  );
}
