/**
 * Composition root: mounts the panels, creates the map (offline by default, Google with a key),
 * wires inputs to the controller as commands, and starts the frame loop.
 */
import './ui/layout.css';
import { Controller, INVALID_INPUTS_MESSAGE, type RunState } from './app/run/controller';
import { clearSavedRun, loadSession } from './app/persist/session';
import { pilotRouteDeg, restoreRun, type RestoreInfo } from './app/persist/runRestore';
import { runToRestore } from './app/persist/runTail';
import { openRunStore } from './app/persist/runStore';
import { SessionSaver, newSessionKey, type SaveStats } from './app/persist/sessionSaver';

import { createCharts } from './charts/chartsPanel';
import { scenarioToJson, ScenarioError } from './io/scenario';
import { PROGRESS_FROM_BYTES, loadScenarioFile, progressText } from './io/scenarioLoadClient';
import { initialCommandDeg, showInForm } from './app/form/loadedScenario';
import { mountUndoBar } from './ui/undoBar';
import type { MapView } from './map/mapView';
import { createMapView, switchMapView, type MapViewResult } from './map/provider';
import { nullMapView } from './map/nullMapView';
import { mountControls } from './ui/controls/controlsPanel';
import { createSteeringInputs } from './input/steeringInputs';
import { mountInputPanel } from './ui/form/inputPanel';
import { showMapNotice } from './ui/mapNotice';
import { mountReadouts } from './ui/readouts';
import { mountSettingsPanel, loadMapSettings, loadNmeaUrl, type MapSettings } from './ui/settingsPanel';
import { mountNmeaPageLink } from './app/nmea/nmeaPageLink';
import { mountNmeaStatus } from './ui/nmeaStatus';
import { mountShareLinkButton } from './ui/shareLinkButton';
import { openSharedScenario } from './app/load/sharedScenario';
import { mountImportButtons } from './ui/importButtons';
import { boundsOfPoints, withMinSpan } from './map/traffic/bounds';
import { importAisTraffic, importGpxRoute } from './app/load/fileImports';
import { mountToolbar } from './ui/toolbar';
import { downloadBlob, downloadText } from './ui/download';
import { chartCsv } from './charts/chartCsv';
import { mountFleetList } from './ui/form/fleetList';
import { mountTrialPanel } from './ui/trials/trialPanel';
import { mountTrafficView } from './app/traffic/trafficView';
import { clickedStartOnLand } from './app/land/startOnLand';
import type { KeptRun } from './app/land/lateLandCheck';
import { LateLand } from './app/land/lateLandPage';
import { LAND_UNCHECKED } from './app/land/lateLandAnswer';
import { mountTrafficPanels } from './ui/traffic/trafficPanels';
import { isOwnShip } from './sim/frame/frameRecord';
import type { ShipsSnapshot } from './sim/ship';
import { mountAutopilotPanel } from './ui/autopilotPanel';
import { createReplay, replaySource } from './app/replay/replay';
import { mountReplayTimeline } from './ui/replayTimeline';
import type { Scenario } from './io/scenario';
import type { MapAnnotation } from './map/mapView';
import { mountEnvironmentPage } from './ui/environmentPage';
import { keepEnvironmentAcrossReload } from './app/form/environmentSettings';

const $ = (id: string) => document.getElementById(id) as HTMLElement;

const notice = $('notice');
const errorBanner = $('error-banner');
const mapNotice = $('map-notice');
let noticeTimer = 0;
function notify(message: string, kind: 'info' | 'error' = 'info'): void {
  const el = kind === 'error' ? errorBanner : notice;
  el.textContent = message;
  window.clearTimeout(noticeTimer);
  noticeTimer = window.setTimeout(() => (el.textContent = ''), kind === 'error' ? 12000 : 8000);
}

let mapView: MapView = nullMapView;
const form = mountInputPanel($('inputs'));
const fleet = mountFleetList($('inputs'));
const readouts = mountReadouts($('readouts'));
const charts = createCharts($('charts'), { exports: { csv: chartCsv, download: downloadBlob } });
const controller = new Controller({
  map: () => mapView,
  notify,
  queueChanged: (ships) => fleet.render(ships),
  follow: (on) => toolbar.setFollow(on),
  timeScaleChanged: (s) => toolbar.setTimeScale(s),
  mapSize: () => {
    const box = $('map').getBoundingClientRect();
    return { widthPx: box.width, heightPx: box.height };
  },
});

// ---- The views subscribe to the run's event stream (app/run/runEvents.ts); none reads the World.
const run = controller.events;
run.on('frame', (e) => {
  // A run's first frame or a replay's jump: the trail and the graphs start again from here.
  if (e.restarted) {
    mapView.clear();
    charts.reset();
  }
  mapView.update(e.frame);
  charts.record(e.frame);
  if (!e.catchUp) readouts.update(e.frame.ship(0) ?? null, e.own.fromStartM, e.own.rudderMaxDeg);
});
run.on('runEnded', () => {
  mapView.clear();
  charts.reset();
  readouts.update(null, 0, controller.helm().maxDeg);
});
run.on('afterFrame', () => charts.render());
run.on('state', ({ state: s }: { state: RunState }) => {
  toolbar.setState(s, form.isValid(), form.problem());
  // A start or reset clears the map's annotations: the drawn route stays on show.
  if (routeAnnotations.length > 0) mapView.setAnnotations(routeAnnotations);
  form.setRunning(s !== 'idle');
  fleet.setEnabled(s === 'idle');
});
run.on('helm', ({ helm }) => {
  // The field shows the command as the ship took it (not while the user is typing in it).
  form.setRudderLimit(Number(helm.maxDeg.toFixed(6)));
  form.setRudderHeld(helm.heldBy !== null);
  const el = form.element('rudderCommandDeg');
  if (document.activeElement !== el) form.set('rudderCommandDeg', Number(helm.commandDeg.toFixed(1)));
});
// The input layer reads the gamepads on the loop's tick (beforeFrame), before the frame's steps.
const steering = createSteeringInputs(window, controller, run, localStorage);

// The own ship's autopilot: heading hold, a route drawn on the map, off.
let routeAnnotations: MapAnnotation[] = [];
const autopilotBox = document.createElement('div');
$('readouts').after(autopilotBox);
// Engine telegraph and environment: ui/environmentPage.ts.
const environmentBox = document.createElement('div');
$('readouts').after(environmentBox);
const environmentPage = mountEnvironmentPage(environmentBox, controller);
// Every change of the environment (the panel's, a loaded file's, an undo's) is stored and set again after
// a reload; a restored run then sets its own over it, as at Start (environmentSettings.ts).
keepEnvironmentAcrossReload(controller.environment, localStorage);
environmentPage.formChanged(form.model());
const autopilot = mountAutopilotPanel(autopilotBox, {
  headingHold: () => controller.setAutopilot({ mode: 'heading' }),
  followRoute: (waypoints) => controller.setAutopilot({ mode: 'route', waypoints }),
  off: () => controller.setAutopilot(null),
  routeChanged: (waypoints) => {
    routeAnnotations = waypoints.map((p, i) => ({ latDeg: p.lat, lngDeg: p.lng, label: `WP${i + 1}` }));
    mapView.setAnnotations(routeAnnotations);
  },
});
const showAutopilot = () => autopilot.update(controller.state !== 'idle', controller.autopilotStatus());
run.on('frame', showAutopilot);
run.on('state', showAutopilot);
run.on('helm', showAutopilot);

// Replay with a timeline: the run so far, or the loaded file.
let loadedScenario: Scenario | null = null;
const replayBox = document.createElement('div');
autopilotBox.after(replayBox);
const replay = createReplay({
  controller,
  source: () => replaySource(controller, loadedScenario),
  beforeOpen: () => {
    if (controller.state !== 'idle') keepForUndo('Replay');
  },
  geodesy: () => mapView.geodesy,
  notify,
});
const replayPanel = mountReplayTimeline(replayBox, replay.handlers);
// On the loop's tick, not a timer: the timeline follows the run, and a replay stops at its end.
run.on('afterFrame', () => replayPanel.update(replay.tick()));

// Imports: a GPX route for the autopilot; AIS CSV tracks replayed as traffic.
const importsBox = document.createElement('div');
autopilotBox.after(importsBox);
mountImportButtons(importsBox, {
  gpxRoute: (file) =>
    void importGpxRoute(file, {
      notify,
      setRoute: (w) => {
        // Show the whole route, with the ship (running) or its start; the map moves first, so the
        // waypoint labels are placed relative to the new view (they are unwrapped round its centre).
        const own = controller.currentSnapshot?.ships[0];
        const start = own ? { lat: own.latDeg, lng: own.lngDeg } : null;
        const pts = start ? [...w, start] : w;
        const b = boundsOfPoints(
          pts.map((p) => p.lat),
          pts.map((p) => p.lng),
          pts.length,
        );
        if (b) mapView.fitBounds(withMinSpan(b, 2000));
        autopilot.setRoute(w);
      },
      running: controller.state !== 'idle',
    }),
  aisCsv: (file) =>
    void importAisTraffic(file, {
      notify,
      ownShip: () => {
        const v = form.values();
        return v ? controller.scenarioFromForm(v).ships[0] : null;
      },
      queued: () => controller.queue.list,
      stopRun: () => {
        if (controller.state !== 'idle') keepForUndo('Import AIS CSV');
      },
      replaceQueue: (ships) => controller.queue.replace(ships),
      loaded: (s) => window.__mtsTraffic?.scenarioLoaded(s),
    }),
});

let loadFile: (file: File) => void = () => {};
const toolbar = mountToolbar($('toolbar'), {
  start: () => {
    errorBanner.textContent = '';
    if (controller.start(form.values())) lateLand.hideUndo();
  },
  pauseResume: () => controller.togglePause(),
  reset: () => keepForUndo('Reset'),
  timeScale: (s) => controller.setTimeScale(s),
  follow: (on) => controller.setFollow(on),
  addShip: () => {
    const v = form.values();
    if (!v) return notify(invalidInputsMessage(), 'error');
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
    if (!v) return notify(invalidInputsMessage(), 'error');
    downloadText('mts-scenario.json', scenarioToJson(controller.scenarioFromForm(v)), 'application/json');
  },
  // Kept as loadFile too: a share link's scenario goes through this same loader (sharedScenario.ts).
  loadScenario: (loadFile = (file: File) => {
    // Read, parsed and validated in a worker (io/scenarioLoadClient.ts): a big file never freezes the page.
    const showProgress = file.size >= PROGRESS_FROM_BYTES;
    void loadScenarioFile(file, (p) => showProgress && notify(progressText(file.name, p))).then(async (r) => {
      try {
        if (!r.ok) throw new ScenarioError(r.issues);
        const s = r.scenario;
        // A ship whose start is on land is refused, as by the CLI (the encounter worker's coastline).
        // While the coastline index is still being built the file loads at once and is checked
        // when the index arrives (undone then if a start is on land): a load never waits for it.
        const landLater = trafficView.encounterStats().land === 'loading';
        const onLand = landLater ? [] : await trafficView.startsOnLand(s.ships);
        if (onLand?.length) throw new ScenarioError(onLand);
        const before = lateLand.beforeLoad();
        // showInForm refuses (throws) before it changes anything: then nothing was changed indeed.
        showInForm(form, s);
        const earlierRun = controller.state !== 'idle' ? keepForUndo('Load scenario') : null;
        controller.useScenario(s);
        loadedScenario = s;
        // The file's command at t = 0, through the command path (the field shows it back).
        controller.setRudderCommandDeg(initialCommandDeg(s.ships[0]), 'form');
        const later = s.ships[0].rudderCommands.filter((c) => c.atS > 0).length;
        const loaded = `Loaded "${s.name ?? file.name}": ${s.ships.length} ship(s)${later ? `, ship 1's ${later} later rudder command(s) replay` : ''}. Press Start.`;
        notify(onLand === null ? `${loaded} ${LAND_UNCHECKED}` : loaded);
        lateLand.loadApplied(s, file.name, loaded, before, earlierRun, landLater);
      } catch (e) {
        const msg = e instanceof ScenarioError ? e.issues.join('; ') : (e as Error).message;
        notify(`${file.name} was not loaded — ${msg}. Nothing was changed.`, 'error');
      }
    });
  }),
});

const undo = mountUndoBar(errorBanner);

/** The late coastline check's page side (lateLandPage.ts): undoing a load, the kept runs on offer. */
const lateLand = new LateLand({
  controller,
  form,
  storage: localStorage,
  loaded: () => loadedScenario,
  setLoaded: (s) => (loadedScenario = s),
  startsOnLand: (ships) => trafficView.startsOnLand(ships),
  hideUndoBar: () => undo.hide(),
  formRestored: () => {
    toolbar.setState(controller.state, form.isValid(), form.problem());
    environmentPage.formChanged(form.model());
    showStartMarker();
  },
  notify,
});

// Share links: "Copy link" packs what Save scenario writes; opening one loads it
// through the file loader once the map (and any restored run) is up.
const shareBox = document.createElement('div');
$('toolbar').after(shareBox);
mountShareLinkButton(shareBox, {
  notify,
  scenarioJson: () => {
    const rec = controller.recorded();
    const v = form.values();
    if (!rec && !v) return (notify(invalidInputsMessage(), 'error'), null);
    return JSON.stringify(rec ? rec.scenario : controller.scenarioFromForm(v!));
  },
});
const openLinkWhenMapReady = () => {
  if (mapView === nullMapView) return void requestAnimationFrame(openLinkWhenMapReady);
  void openSharedScenario(location.hash, {
    load: (json) => loadFile(new File([json], 'The share link', { type: 'application/json' })),
    notify,
    clearFragment: () => history.replaceState(null, '', location.pathname + location.search),
  });
};
openLinkWhenMapReady();

/** Said when an action needs the form while a field is invalid: which field, and what is wrong. */
function invalidInputsMessage(): string {
  const p = form.problem();
  return p ? `Correct the marked fields first: ${p}` : INVALID_INPUTS_MESSAGE;
}

/**
 * Ends the run (Reset, or a file loaded over it) but keeps it one Undo away; returns the kept run
 * (its ships, and what offers it again: a load undone later puts it back), or null when none.
 */
function keepForUndo(what: string): KeptRun | null {
  const rec = controller.recorded();
  const checkpoint = controller.checkpoint() ?? undefined;
  controller.reset();
  clearSavedRun(localStorage);
  if (!rec) return null;
  const tS = (rec.stepCount * rec.scenario.dtS).toFixed(1);
  const kept: KeptRun = {
    ships: rec.scenario.ships,
    offer: () => {
      lateLand.offered(kept);
      undo.show(`${what}: your run at t = ${tS} s is kept.`, () => {
        controller.startScenario(rec.scenario, rec.stepCount, true, checkpoint);
        lateLand.broughtBack(kept);
        showRestoredRoute();
        notify(`Your run is back at t = ${tS} s, paused. Press Resume to go on.`);
      });
    },
  };
  kept.offer();
  return kept;
}

fleet.onRemove((i) => controller.queue.remove(i));

form.onChange((id) => {
  toolbar.setState(controller.state, form.isValid(), form.problem());
  environmentPage.formChanged(form.model());
  if (id === 'latDeg' || id === 'lngDeg') showStartMarker();
});
form.onRudderCommand((deg) => controller.setRudderCommandDeg(deg, 'form'));

function showStartMarker(): void {
  const lat = form.value('latDeg');
  const lng = form.value('lngDeg');
  mapView.setStartMarker(lat !== null && lng !== null ? { lat, lng } : null);
}

function attachMap(r: MapViewResult): void {
  mapView = r.view;
  showMapNotice(mapNotice, r);
  mapView.onClick((p) => {
    // While a route is being drawn, a click is a waypoint.
    if (autopilot.takeMapClick(p)) return;
    // A click while running asks nothing and changes nothing.
    if (controller.state !== 'idle') return;
    const [lat, lng] = [Number(p.lat.toFixed(6)), Number(p.lng.toFixed(6))];
    // The start moves at once; the encounter worker's coastline answers "on land?" when it can
    // (seconds after page load while its index is built): on land, the start goes back, with why.
    const before = form.texts();
    form.set('latDeg', lat);
    form.set('lngDeg', lng);
    showStartMarker();
    void clickedStartOnLand(trafficView, form.values(), lat, lng, controller.loadedShipName).then(
      (landMessage) => {
        if (!landMessage) return;
        const still = form.value('latDeg') === lat && form.value('lngDeg') === lng;
        if (controller.state !== 'idle' || !still) return notify(landMessage, 'error');
        form.restoreTexts({ ...form.texts(), latDeg: before.latDeg, lngDeg: before.lngDeg });
        toolbar.setState(controller.state, form.isValid(), form.problem());
        showStartMarker();
        notify(`${landMessage} The start is back at ${before.latDeg}°, ${before.lngDeg}°.`, 'error');
      },
    );
  });
  showStartMarker();
  mapView.setFollow(controller.isFollowing);
  controller.redraw();
}

function mapOptions(s: MapSettings) {
  const lat = form.value('latDeg');
  const lng = form.value('lngDeg');
  const center = lat !== null && lng !== null ? { lat, lng } : undefined;
  // Zoom 14 (≈ 5 km across): a VLCC turning circle (≈ 750 m) is clearly visible from the first minute.
  return { ...s, center, zoom: 14, onReplaced: attachMap };
}

// NMEA 0183 / AIS out to the bridge: off unless Settings or ?nmea= gives an address.
const nmea = mountNmeaPageLink({
  light: mountNmeaStatus($('settings').parentElement ?? document.body),
  events: controller.events,
  notify,
  clearProblem: () => {
    if (errorBanner.textContent?.startsWith('NMEA bridge')) errorBanner.textContent = '';
  },
  savedUrl: loadNmeaUrl(),
  search: location.search,
});

mountSettingsPanel($('settings'), {
  onNmeaApply: (url) => nmea.apply(url),
  initialNmeaUrl: nmea.initialUrl,
  onApply: (settings) => {
    // Views read snapshots every frame: stop drawing on the old map before it is destroyed.
    const previous = mapView === nullMapView ? null : mapView;
    mapView = nullMapView;
    void switchMapView(previous, $('map'), mapOptions(settings)).then((r) => {
      attachMap(r);
      if (controller.state !== 'idle')
        notify(
          'Map changed: the trail goes on from here. The running ship keeps the geodesy it started with; Reset and Start to use the new map’s.',
        );
    });
  },
});

// Restore what a reload would otherwise lose: the inputs and the run (its checkpoint in IndexedDB,
// read while the map is being made; or, where IndexedDB could not be used, in localStorage).
const saved = loadSession(localStorage);
const runStore = openRunStore();
runStore.catch(() => {}); // the saver says why, once, when there is a run to save
const storedRead = saved?.stored
  ? runStore.then(async (store) => {
      const t0 = performance.now();
      const cp = await store.get(saved.stored!.key);
      return { cp, readMs: performance.now() - t0 };
    })
  : null;
storedRead?.catch(() => {});
let restoreInfo: RestoreInfo | null = null;
/** True until the saved run is restored (or found not restorable): no save overwrites it before. */
let restoring = true;
if (saved) {
  form.restoreTexts(saved.texts);
  if (saved.timeScale) controller.setTimeScale(saved.timeScale);
}
toolbar.setState(controller.state, form.isValid(), form.problem());
// The Controls panel and the keyboard start from the command the form shows, not from 0.
const formCommandDeg = form.value('rudderCommandDeg');
if (formCommandDeg !== null) controller.setRudderCommandDeg(formCommandDeg, 'form');

void createMapView($('map'), mapOptions(loadMapSettings()))
  .then(async (r) => {
    attachMap(r);
    try {
      let readMs: number | undefined;
      let run = saved?.run;
      if (storedRead) {
        const got = await storedRead;
        readMs = got.readMs;
        run = { ...runToRestore(got.cp, saved?.stored?.tail), checkpoint: got.cp };
      }
      if (run && run.stepCount > 0) {
        const s = run.scenario;
        controller.queue.replace(s.ships.slice(1));
        // Before the first draw: the map trails every ship it is not told otherwise about (the
        // traffic view tells it at its next frame) — a 5 000-ship fleet's first draw would build
        // 5 000 outlines and trails. The own ships, as the traffic view trails them in a big fleet.
        const own = s.ships.flatMap((x, i) => ((x.role ?? 'own') === 'own' ? [i] : []));
        mapView.setShipStyle({ trailed: own.length ? own : [0], selected: [] });
        restoreInfo = { ...restoreRun(controller, s, run.stepCount, run.checkpoint), readMs };
        showRestoredRoute();
        notify(
          `Restored your run at t = ${controller.currentSnapshot?.tS.toFixed(1)} s. Press Resume to go on.${restoreInfo.note}`,
        );
      }
    } catch (e) {
      notify(
        `Your previous run could not be restored (${(e as Error).message}); your inputs are kept.`,
        'error',
      );
    }
  })
  .finally(() => (restoring = false))
  // A run saved before its file's late coastline check came back unchecked: checked now.
  .then(() => lateLand.checkRestored());

const controls = mountControls($('controls'), controller, steering, localStorage);
run.on('afterFrame', () => controls.show());
const trials = mountTrialPanel($('trials'), {
  controller,
  form,
  notify,
});

// The session: texts in localStorage, the run's checkpoint in IndexedDB under this page's key
// (app/persist/sessionSaver.ts; localStorage alone, said once, where IndexedDB cannot be used).
const sessionSaver = new SessionSaver({
  storage: localStorage,
  store: runStore,
  key: newSessionKey(),
  notify,
});
const sessionRun = {
  get world() {
    return controller.currentWorld;
  },
  checkpoint: () => controller.checkpoint(),
  recorded: () => controller.recorded(),
};
function persist(leaving = false): void {
  if (restoring) return;
  sessionSaver.save(form.texts(), controller.timeScale, sessionRun, leaving);
}

/** The page's own autopilot came back on a route: show that route on the map and in the panel again. */
function showRestoredRoute(): void {
  const w = controller.currentWorld;
  const route = w && controller.autopilotStatus()?.mode === 'route' ? pilotRouteDeg(w, 0) : null;
  if (route) autopilot.setRoute(route);
}
window.setInterval(persist, 2000);
// IndexedDB writes finish later: write on hidden (the last moment a write reliably completes,
// then the tab may be discarded) and on pagehide; an unfinished one leaves the last periodic save.
window.addEventListener('pagehide', () => persist(true));
document.addEventListener('visibilitychange', () => {
  if (document.visibilityState === 'hidden') persist(true);
});

// For the end-to-end tests and the curious: read-only handles.
declare global {
  interface Window {
    __mts: {
      snapshot(): ShipsSnapshot | null;
      map(): MapView;
      state(): RunState;
      chartPoints(chart: 'heading' | 'rot', shipIndex?: number): number;
      /** The charts' ship selection (charts.setCharted) and redraw count, for tests and the bench. */
      charts: Pick<typeof charts, 'setCharted' | 'charted' | 'redrawCount'>;
      trialResult(): ReturnType<typeof trials.lastResult>;
      /** How the last reload restored the run (runRestore.ts), or null. */
      restoreInfo(): RestoreInfo | null;
      /** What the session's last save did (app/persist/sessionSaver.ts). */
      sessionSave(): SaveStats;
      /** The replay timeline's figures (app/replay/replay.ts). */
      replay(): ReturnType<typeof replay.stats>;
      ktFit(): ReturnType<typeof trials.lastFit>;
      /** Track CSV rows the run holds (bench:page --long). */
      recordedRows(): number;
    };
  }
}
window.__mts = {
  // A plain copy (every ship's object) of the latest frame record (sim/frame/frameRecord.ts).
  snapshot: () => {
    const s = controller.currentSnapshot;
    return s && { tS: s.tS, stepCount: s.stepCount, ships: s.ships };
  },
  map: () => mapView,
  state: () => controller.state,
  chartPoints: (chart, shipIndex) => charts.pointCount(chart, shipIndex),
  charts,
  trialResult: () => trials.lastResult(),
  restoreInfo: () => restoreInfo,
  sessionSave: () => sessionSaver.stats(),
  replay: () => replay.stats(),
  ktFit: () => trials.lastFit(),
  recordedRows: () => controller.recordedRows(),
};

// The page at traffic scale: Traffic table, Alarms, Selected ships, Generate traffic.
const trafficStrip = document.createElement('div');
$('map').after(trafficStrip);
const trafficSide = document.createElement('div');
$('readouts').after(trafficSide);
const trafficView = mountTrafficView({
  controller,
  map: () => mapView,
  // The one place that tells the charts which ships to draw (own + selected).
  // The charts always show the own ships: hand them only the selected others (by the run's roles).
  chartShips: (indices) =>
    charts.setCharted((indices ?? []).filter((i) => !isOwnShip(controller.currentSnapshot, i))),
  panels: mountTrafficPanels(trafficStrip, trafficSide, localStorage),
  formValues: () => form.values(),
  notify,
  queueChanged: () => fleet.render(controller.queue.list),
});
window.__mtsTraffic = trafficView;
