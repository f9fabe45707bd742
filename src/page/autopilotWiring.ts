/**
 * The own ship's autopilot on the page: heading hold, a route drawn on the map (its waypoints
 * shown as WP1, WP2, … and kept on show across Start and Reset), off.
 */
import type { Controller } from '../app/run/controller';
import type { MapAnnotation, MapView } from '../map/mapView';
import { mountAutopilotPanel, type AutopilotPanel } from '../ui/autopilotPanel';

export interface PageAutopilot {
  readonly panel: AutopilotPanel;
  /** The drawn route's labels (a start or reset clears the map's annotations: put them back). */
  routeAnnotations(): readonly MapAnnotation[];
  /** The page's own autopilot came back on a route: show that route on the map and in the panel again. */
  showRestoredRoute(): void;
}

export function mountPageAutopilot(
  container: HTMLElement,
  controller: Controller,
  map: () => MapView,
): PageAutopilot {
  let annotations: MapAnnotation[] = [];
  const panel = mountAutopilotPanel(container, {
    headingHold: () => controller.setAutopilot({ mode: 'heading' }),
    followRoute: (waypoints) => controller.setAutopilot({ mode: 'route', waypoints }),
    off: () => controller.setAutopilot(null),
    routeChanged: (waypoints) => {
      annotations = waypoints.map((p, i) => ({ latDeg: p.lat, lngDeg: p.lng, label: `WP${i + 1}` }));
      map().setAnnotations(annotations);
    },
  });
  // The panel follows the run: each frame, and when the state or the helm changes.
  const show = () => panel.update(controller.state !== 'idle', controller.autopilotStatus());
  controller.events.on('frame', show);
  controller.events.on('state', show);
  controller.events.on('helm', show);
  return {
    panel,
    routeAnnotations: () => annotations,
    showRestoredRoute: () => {
      const route = controller.autopilotRouteDeg();
      if (route) panel.setRoute(route);
    },
  };
}
