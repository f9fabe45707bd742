/**
 * Share links: "Copy link" packs what Save scenario writes; a link opened loads it through the
 * file loader (the same checks as a file) once the map, and any restored run, is up.
 */
import { openSharedScenario } from '../app/load/sharedScenario';
import { mountShareLinkButton } from '../ui/shareLinkButton';
import type { PageParts } from './pageParts';

export type PageShareLinkDeps = Pick<PageParts, 'controller' | 'form' | 'invalidInputsMessage' | 'notify'> & {
  /** True once the map is shown. */
  mapReady(): boolean;
  loadFile(file: File): void;
};

export function mountPageShareLink(container: HTMLElement, d: PageShareLinkDeps): void {
  const { controller, form, notify } = d;
  mountShareLinkButton(container, {
    notify,
    scenarioJson: () => {
      const rec = controller.recorded();
      const v = form.values();
      if (!rec && !v) return (notify(d.invalidInputsMessage(), 'error'), null);
      return JSON.stringify(rec ? rec.scenario : controller.scenarioFromForm(v!));
    },
  });
  const openWhenMapReady = () => {
    if (!d.mapReady()) return void requestAnimationFrame(openWhenMapReady);
    void openSharedScenario(location.hash, {
      load: (json) => d.loadFile(new File([json], 'The share link', { type: 'application/json' })),
      notify,
      clearFragment: () => history.replaceState(null, '', location.pathname + location.search),
    });
  };
  openWhenMapReady();
}
