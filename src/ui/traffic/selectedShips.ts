/**
 * The "Selected ships" region: the current values of the ships picked on the map or in the
 * Traffic table, in columns beside the own ship's (heading, rate of turn, rudder, SOG, COG,
 * position, CPA/TCPA to the own ship), each with "Deselect" and — before Start, for a ship
 * queued from a file — "Remove". Rebuilt when the selection changes, values refreshed with the
 * Traffic table (a few times a second).
 */
import type { SelectedShipValues, SelectedShipsView } from '../../app/traffic/trafficPanels';
import { formatHeading, formatSigned } from '../format';
import { cogDegOf, sogKnOf } from '../../sim/overGround';
import { degPerSToDegPerMin } from '../../units/units';

interface Quantity {
  readonly label: string;
  readonly text: (v: SelectedShipValues) => string;
}

const dash = (x: number, digits: number) => (Number.isFinite(x) ? formatSigned(x, digits) : '—');

const QUANTITIES: readonly Quantity[] = [
  { label: 'Role', text: (v) => v.role },
  { label: 'Heading (°)', text: (v) => formatHeading(v.ship.headingDeg) },
  { label: 'Rate of turn (°/min)', text: (v) => formatSigned(degPerSToDegPerMin(v.ship.rotDegPerS), 1) },
  { label: 'Rudder angle (°)', text: (v) => formatSigned(v.ship.rudderDeg, 1) },
  { label: 'SOG (kn)', text: (v) => sogKnOf(v.ship).toFixed(2) },
  { label: 'COG (°)', text: (v) => formatHeading(cogDegOf(v.ship)) },
  { label: 'Latitude (°)', text: (v) => v.ship.latDeg.toFixed(6) },
  { label: 'Longitude (°)', text: (v) => v.ship.lngDeg.toFixed(6) },
  { label: 'CPA (NM)', text: (v) => dash(v.cpaNm, 2) },
  { label: 'TCPA (min)', text: (v) => dash(v.tcpaMin, 1) },
];

export interface SelectedShipsPanel extends SelectedShipsView {
  readonly element: HTMLElement;
}

export function mountSelectedShips(container: HTMLElement): SelectedShipsPanel {
  const section = document.createElement('section');
  section.className = 'selected-ships';
  section.setAttribute('aria-label', 'Selected ships');
  const title = document.createElement('h2');
  title.textContent = 'Selected ships';
  const hint = document.createElement('p');
  hint.className = 'selected-hint';
  hint.textContent = 'Click a ship on the map or in the Traffic table to compare it with yours.';
  const table = document.createElement('table');
  table.className = 'selected-table';
  section.append(title, hint, table);
  container.append(section);

  let deselect: (i: number) => void = () => {};
  let remove: (i: number) => void = () => {};
  let shownKey = '';
  const cells: HTMLTableCellElement[][] = [];

  function rebuild(columns: readonly SelectedShipValues[], removable: (index: number) => boolean): void {
    table.replaceChildren();
    cells.length = 0;
    const head = table.createTHead().insertRow();
    head.append(document.createElement('th'));
    for (const v of columns) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = v.ship.name;
      head.append(th);
    }
    const body = table.createTBody();
    for (const q of QUANTITIES) {
      const tr = body.insertRow();
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = q.label;
      tr.append(th);
      cells.push(columns.map(() => tr.insertCell()));
    }
    const actions = body.insertRow();
    actions.append(document.createElement('th'));
    for (const v of columns) {
      const td = actions.insertCell();
      if (v.role === 'own' && columns[0] === v) continue;
      const b = button('Deselect', `Deselect ${v.ship.name}`, () => deselect(v.ship.index));
      td.append(b);
      if (removable(v.ship.index))
        td.append(
          ' ',
          button('Remove', `Remove ${v.ship.name}`, () => remove(v.ship.index)),
        );
    }
  }

  return {
    element: section,
    update(columns, removable) {
      hint.hidden = columns.length > 1;
      const key = columns.map((v) => `${v.ship.index}:${v.ship.name}:${removable(v.ship.index)}`).join('|');
      if (key !== shownKey) {
        shownKey = key;
        rebuild(columns, removable);
      }
      QUANTITIES.forEach((q, r) =>
        columns.forEach((v, c) => {
          const text = q.text(v);
          const cell = cells[r][c];
          if (cell.textContent !== text) cell.textContent = text;
        }),
      );
    },
    onDeselect(h) {
      deselect = h;
    },
    onRemove(h) {
      remove = h;
    },
  };
}

function button(text: string, label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.setAttribute('aria-label', label);
  b.addEventListener('click', onClick);
  return b;
}
