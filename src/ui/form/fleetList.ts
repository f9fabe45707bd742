/**
 * The extra ships queued to start with the form's ship (for comparing, e.g. two T′ values), each
 * with "Remove". A long queue (generated or loaded traffic) is summed up in one line instead: the
 * Traffic table lists those ships, and a selected one can be removed there.
 */
import type { ScenarioShip } from '../../io/scenario';

/** Queues longer than this are summed up, not listed ship by ship. */
export const MAX_LISTED_SHIPS = 5;

export interface FleetList {
  render(ships: readonly ScenarioShip[]): void;
  onRemove(handler: (index: number) => void): void;
  setEnabled(on: boolean): void;
}

export function mountFleetList(container: HTMLElement): FleetList {
  const wrap = document.createElement('div');
  wrap.className = 'fleet-wrap';
  const title = document.createElement('h3');
  title.textContent = 'Other ships';
  title.className = 'sr-heading';
  const list = document.createElement('ul');
  list.className = 'fleet';
  list.setAttribute('aria-label', 'Other ships');
  wrap.append(list);
  container.append(wrap);
  let remove: (i: number) => void = () => {};
  let enabled = true;
  return {
    render(ships) {
      list.replaceChildren();
      if (ships.length > MAX_LISTED_SHIPS) {
        const li = document.createElement('li');
        li.textContent = `${ships.length} other ships queued: see the Traffic table (select a ship there to remove it).`;
        list.append(li);
        return;
      }
      ships.forEach((s, i) => {
        const li = document.createElement('li');
        const m = s.model;
        const desc =
          m.type === 'nomoto'
            ? `K′ ${m.kPrime}, T′ ${m.tPrime}`
            : m.type === 'recorded'
              ? `recorded track of ${m.track.length} points`
              : `MMG ${m.preset ?? 'custom'}`;
        li.textContent = `${s.name}: ${desc}, ${s.speedKn} kn, rudder ${s.rudderCommands[0]?.deg ?? 0}° `;
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = 'Remove';
        b.disabled = !enabled;
        b.setAttribute('aria-label', `Remove ${s.name}`);
        b.addEventListener('click', () => remove(i));
        li.append(b);
        list.append(li);
      });
    },
    onRemove(h) {
      remove = h;
    },
    setEnabled(on) {
      enabled = on;
      for (const b of list.querySelectorAll('button')) b.disabled = !on;
    },
  };
}
