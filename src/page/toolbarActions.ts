/**
 * What the toolbar's buttons do that is more than one command: Add ship (queue the form's ship),
 * Export track CSV, Save scenario (the run so far with its commands, or the form's ship).
 */
import { scenarioToJson } from '../io/scenario';
import { downloadText } from '../ui/download';
import type { PageParts } from './pageParts';

export type ToolbarActionDeps = Pick<PageParts, 'controller' | 'form' | 'invalidInputsMessage' | 'notify'>;

export function toolbarActions(d: ToolbarActionDeps) {
  const { controller, form, notify } = d;
  return {
    addShip: () => {
      const v = form.values();
      if (!v) return notify(d.invalidInputsMessage(), 'error');
      const ship = controller.scenarioFromForm(v).ships[0];
      const added = controller.queue.add(ship);
      notify(
        `Added ${added.name} (${ship.model.type === 'mmg' ? `MMG ${ship.model.preset ?? 'custom'}` : `K′ ${v.kPrime}, T′ ${v.tPrime}`}). Change the form for your own ship and press Start: both sail together.`,
      );
    },
    exportCsv: () => {
      downloadText('mts-track.csv', controller.trackCsv(), 'text/csv');
      const thinned = controller.trackCsvNote();
      if (thinned) notify(`Exported mts-track.csv. ${thinned}`);
    },
    saveScenario: () => {
      const rec = controller.recorded();
      const v = form.values();
      if (rec) return downloadText('mts-scenario.json', scenarioToJson(rec.scenario), 'application/json');
      if (!v) return notify(d.invalidInputsMessage(), 'error');
      downloadText('mts-scenario.json', scenarioToJson(controller.scenarioFromForm(v)), 'application/json');
    },
  };
}
