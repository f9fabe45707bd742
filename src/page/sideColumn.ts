/**
 * The side column under Current values, in page order: the engine telegraph and environment, the
 * own ship's autopilot, the imports, and the replay with its timeline.
 */
import { keepEnvironmentAcrossReload } from '../app/form/environmentSettings';
import { createReplay, replaySource, type Replay } from '../app/replay/replay';
import type { Scenario } from '../io/scenario';
import { mountEnvironmentPage, type EnvironmentPage } from '../ui/environmentPage';
import { mountReplayTimeline } from '../ui/replayTimeline';
import { mountPageAutopilot, type PageAutopilot } from './autopilotWiring';
import { boxAfter } from './boxAfter';
import { mountPageImports } from './imports';
import type { PageParts } from './pageParts';

export interface SideColumn {
  readonly environment: EnvironmentPage;
  readonly autopilot: PageAutopilot;
  readonly replay: Replay;
}

export function mountSideColumn(
  readouts: HTMLElement,
  parts: PageParts,
  loaded: () => Scenario | null,
  storage: Storage,
): SideColumn {
  const { controller, notify } = parts;
  // Each box goes right after its anchor, so the last made comes first.
  const autopilotBox = boxAfter(readouts);
  const environment = mountEnvironmentPage(boxAfter(readouts), controller);
  // Every change of the environment (the panel's, a loaded file's, an undo's) is stored and set again after
  // a reload; a restored run then sets its own over it, as at Start (environmentSettings.ts).
  keepEnvironmentAcrossReload(controller.environment, storage);
  environment.formChanged(parts.form.model());
  const autopilot = mountPageAutopilot(autopilotBox, controller, parts.map);

  // Replay with a timeline: the run so far, or the loaded file.
  const replay = createReplay({
    controller,
    source: () => replaySource(controller, loaded()),
    beforeOpen: () => {
      if (controller.state !== 'idle') parts.keepForUndo('Replay');
    },
    geodesy: () => parts.map().geodesy,
    notify,
  });
  const replayPanel = mountReplayTimeline(boxAfter(autopilotBox), replay.handlers);
  // On the loop's tick, not a timer: the timeline follows the run, and a replay stops at its end.
  controller.events.on('afterFrame', () => replayPanel.update(replay.tick()));
  mountPageImports(boxAfter(autopilotBox), { ...parts, autopilot: autopilot.panel });
  return { environment, autopilot, replay };
}
