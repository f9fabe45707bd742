/**
 * Share links: "Copy link" packs what Save scenario writes; a link opened loads it through the
 * file loader (the same checks as a file) once the map, and any restored run, is up — and so does
 * a link pasted into this tab later (hashchange). A refused link says what is on screen.
 */
import { openSharedScenario } from '../app/load/sharedScenario';
import { mountShareLinkButton } from '../ui/shareLinkButton';
import type { PageParts } from './pageParts';

export type PageShareLinkDeps = Pick<PageParts, 'controller' | 'form' | 'invalidInputsMessage' | 'notify'> & {
  /** True when the page came up with inputs of its own (a reload, or the last inputs saved). */
  restoredInputs(): boolean;
  loadFile(file: File): void;
};

export interface PageShareLink {
  /** Opens the link the page came with, if any (call once the map and any restored run are up), and from then on every link pasted into this tab. */
  openLinks(): void;
}

export function mountPageShareLink(container: HTMLElement, d: PageShareLinkDeps): PageShareLink {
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
  /** What a refused link leaves on screen; `atLoad`: the link came with the page. */
  const shown = (atLoad: boolean) => {
    const snap = controller.currentSnapshot;
    if (controller.state !== 'idle' && snap)
      return `Your run at t = ${snap.tS.toFixed(1)} s is shown, as it was`;
    return atLoad && !d.restoredInputs() ? 'The default page is shown' : 'The page is shown as it was';
  };
  const open = (atLoad: boolean) =>
    void openSharedScenario(location.hash, {
      load: (json) => d.loadFile(new File([json], 'The share link', { type: 'application/json' })),
      notify,
      clearFragment: () => history.replaceState(null, '', location.pathname + location.search),
      shown: () => shown(atLoad),
    });
  return {
    openLinks: () => {
      open(true);
      // a link pasted into the address bar of this tab: no reload, only a change of hash
      window.addEventListener('hashchange', () => open(false));
    },
  };
}
