/**
 * Mounts the panels of the page at traffic scale: the Traffic table and Alarms in a strip under
 * the map (shown once there is more than one ship), Selected ships and "Generate traffic" under
 * the current values.
 */
import type { TrafficPanels } from '../../app/traffic/trafficPanels';
import { mountAlarmsList } from './alarmsList';
import { mountGenerateTraffic } from './generateTraffic';
import { mountSelectedShips } from './selectedShips';
import { mountTrafficTable } from './trafficTable';
import './traffic.css';

export function mountTrafficPanels(
  below: HTMLElement,
  side: HTMLElement,
  storage: Storage | null = null,
): TrafficPanels {
  below.classList.add('traffic-strip');
  below.hidden = true;
  return {
    showStrip(on) {
      below.hidden = !on;
    },
    table: mountTrafficTable(below),
    alarms: mountAlarmsList(below, storage),
    selected: mountSelectedShips(side),
    generate: mountGenerateTraffic(side),
  };
}
