/**
 * The ships queued to start beside the form's ship ("Add ship", or the other ships of a loaded
 * file). Changed only through these methods, which tell the view (the "Other ships" list).
 */
import type { ScenarioShip } from '../../io/scenario';
import { queuedShip } from '../form/formScenario';

export class ShipQueue {
  private ships: ScenarioShip[] = [];

  constructor(private readonly changed: (ships: readonly ScenarioShip[]) => void = () => {}) {}

  get list(): readonly ScenarioShip[] {
    return this.ships;
  }

  /** Queues a copy of `ship` as another own ship ("Ship N"); returns it. */
  add(ship: ScenarioShip): ScenarioShip {
    const q = queuedShip(ship, `Ship ${this.ships.length + 2}`);
    this.ships = [...this.ships, q];
    this.changed(this.ships);
    return q;
  }

  remove(index: number): void {
    this.ships = this.ships.filter((_, i) => i !== index);
    this.changed(this.ships);
  }

  /** The queue becomes `ships` (as given: a loaded or restored file keeps each ship's role). */
  replace(ships: readonly ScenarioShip[]): void {
    this.ships = [...ships];
    this.changed(this.ships);
  }
}
