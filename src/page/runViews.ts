/**
 * What the controller tells the page's panels: the run's state (toolbar, form read-only, the
 * list of other ships), the helm as the ship took it (the form's rudder field), follow and time scale.
 */
import type { ControllerViews, RunState } from '../app/run/controller';
import type { ChartsPanel } from '../charts/chartsPanel';
import type { MapAnnotation, MapView } from '../map/mapView';
import type { FleetList } from '../ui/form/fleetList';
import type { InputPanel } from '../ui/form/inputPanel';
import type { Readouts } from '../ui/readouts';
import type { Toolbar } from '../ui/toolbar';
import type { Notify } from './notices';

export interface RunViewParts {
  map(): MapView;
  readonly charts: ChartsPanel;
  readonly readouts: Readouts;
  readonly form: InputPanel;
  readonly fleet: FleetList;
  toolbar(): Toolbar;
  /** The gamepads, polled each frame once the Controls panel is mounted. */
  poll(nowMs: number): void;
  /** The drawn route's labels: a start or reset clears the map's annotations, they stay on show. */
  routeAnnotations(): readonly MapAnnotation[];
  readonly mapBox: HTMLElement;
  readonly notify: Notify;
}

export function runViews(p: RunViewParts): ControllerViews {
  const { form, fleet } = p;
  return {
    map: p.map,
    charts: p.charts,
    readouts: p.readouts,
    poll: p.poll,
    notify: p.notify,
    stateChanged: (s: RunState) => {
      p.toolbar().setState(s, form.isValid(), form.problem());
      const route = p.routeAnnotations();
      if (route.length > 0) p.map().setAnnotations(route);
      form.setRunning(s !== 'idle');
      fleet.setEnabled(s === 'idle');
    },
    helmChanged: (helm) => {
      // The field shows the command as the ship took it (not while the user is typing in it).
      form.setRudderLimit(Number(helm.maxDeg.toFixed(6)));
      form.setRudderHeld(helm.heldBy !== null);
      const el = form.element('rudderCommandDeg');
      if (document.activeElement !== el) form.set('rudderCommandDeg', Number(helm.commandDeg.toFixed(1)));
    },
    queueChanged: (ships) => fleet.render(ships),
    follow: (on) => p.toolbar().setFollow(on),
    timeScaleChanged: (s) => p.toolbar().setTimeScale(s),
    mapSize: () => {
      const box = p.mapBox.getBoundingClientRect();
      return { widthPx: box.width, heightPx: box.height };
    },
  };
}
