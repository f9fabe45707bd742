/**
 * What the page's flows share: the controller, the form, the map shown, the traffic view, the
 * late coastline check and the message lines. main.ts makes one and hands it to each flow; a
 * flow's own deps type says which of these it uses (Pick<PageParts, …>). Getters, because the
 * parts are made in the page's order and a flow only calls them later, on a user action.
 */
import type { Controller } from '../app/run/controller';
import type { KeptRun } from '../app/land/lateLandCheck';
import type { LateLand } from '../app/land/lateLandPage';
import type { TrafficView } from '../app/traffic/trafficView';
import type { MapView } from '../map/mapView';
import type { InputPanel } from '../ui/form/inputPanel';
import type { Notify } from './notices';

export interface PageParts {
  readonly controller: Controller;
  readonly form: InputPanel;
  readonly notify: Notify;
  /** The map shown now (a null view while none is). */
  map(): MapView;
  traffic(): TrafficView;
  lateLand(): LateLand;
  /** Ends the run but keeps it one Undo away (page/runKeeper.ts). */
  keepForUndo(what: string): KeptRun | null;
  /** Said when an action needs the form while a field is invalid: which field, and what is wrong. */
  invalidInputsMessage(): string;
  /** The run came back on the own ship's route: show the route again. */
  showRestoredRoute(): void;
}
