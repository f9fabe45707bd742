import { describe, expect, it } from 'vitest';

import { checkRestoredRun, lateLandAnswer, type LateLandDeps } from '../../../../src/app/land/lateLandAnswer';
import { uncheckedLoad, type KeptRun } from '../../../../src/app/land/lateLandCheck';
import type { Scenario, ScenarioShip } from '../../../../src/io/scenario';

/** A ship; "on land" in the stand-in coastline below when its latitude is 60° or more. */
const ship = (name: string, latDeg: number, headingDeg = 0) =>
  ({ name, start: { latDeg, lngDeg: 0, headingDeg } }) as ScenarioShip;
const fileShips = [ship('Own', 10), ship('Other', 60)];
const file = { name: 'F', ships: fileShips } as unknown as Scenario;
const ISSUE = 'ships[1] ("Other"): starts on land';

/** The page as the answer sees it; `log` records what the answer did. */
function page(o: {
  run?: ScenarioShip[] | null;
  kept?: KeptRun | null;
  loaded?: boolean;
  cameBack?: KeptRun;
  /** The file's traffic as generated without the coastline, when the CLI refuses it. */
  refusedTraffic?: ScenarioShip[];
}) {
  const log: string[] = [];
  const state = { run: o.run ?? null, kept: o.kept ?? null, messages: [] as string[] };
  const deps: LateLandDeps<string> = {
    isLoaded: (s) => (o.loaded ?? true) && s === file,
    runShips: () => state.run,
    runCameBackFrom: (k) => k === o.cameBack,
    keptRun: () => state.kept,
    hideUndo: () => (log.push('hide'), (state.kept = null)),
    startsOnLand: async (ships) => ships.filter((s) => s.start.latDeg >= 60).map((s) => `${s.name} on land`),
    refusedTrafficIn: (_s, ships) =>
      !!o.refusedTraffic && !!ships?.some((x) => o.refusedTraffic?.includes(x)),
    stopRun: () => (log.push('stop'), (state.run = null)),
    undoLoad: (before) => log.push(`undo to ${before}`),
    onWater: () => log.push('water'),
    notify: (m) => state.messages.push(m),
  };
  return { deps, log, state };
}
const kept = (name: string, ships: ScenarioShip[], log: string[]): KeptRun => ({
  ships,
  offer: () => log.push(`offer ${name}`),
});

describe('the late coastline answer for a file found on land', () => {
  it('Start, then Reset before the answer: the kept run of the file is not offered back', async () => {
    const p = page({});
    p.state.kept = kept('file run', fileShips, p.log);
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', null, null), [ISSUE]);
    expect(p.log).toEqual(['hide', 'undo to before']);
    expect(p.state.messages[0]).toBe(
      `f.json was refused — ${ISSUE}. Found once the coastline was ready: the page is back to before the load.`,
    );
  });

  it('…and when the load had replaced a run, that one is offered again instead', async () => {
    const p = page({});
    const earlier = kept('earlier', [ship('Mine', 10)], p.log);
    p.state.kept = kept('file run', fileShips, p.log);
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', earlier, null), [ISSUE]);
    expect(p.log).toEqual(['offer earlier', 'undo to before']);
  });

  it('a file B loaded over a run of A: when A is found on land, that run is not on offer either', async () => {
    const p = page({ loaded: false });
    p.state.kept = kept('A run', fileShips, p.log);
    await lateLandAnswer(p.deps, file, 'a.json', 'Loaded', uncheckedLoad('before A', null, null), [ISSUE]);
    expect(p.log).toEqual(['hide']);
    expect(p.state.messages[0]).toContain('a.json was refused');
  });

  it('a run of the file going: stopped, the page back to before the load, the replaced run on offer', async () => {
    const p = page({ run: fileShips });
    const earlier = kept('earlier', [ship('Mine', 10)], p.log);
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', earlier, null), [ISSUE]);
    expect(p.log).toEqual(['stop', 'undo to before', 'offer earlier']);
    expect(p.state.messages[0]).toContain(
      'the run started from it is stopped; the page is back to before the load (Undo brings back the run it replaced).',
    );
    expect(p.state.messages[0]).not.toContain('Nothing was changed');
  });

  it('a run of the file whose ship was turned after the load is still checked as it is (no heading key)', async () => {
    const p = page({ run: [ship('Own', 10), ship('Other', 60, 45)] });
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', null, null), [ISSUE]);
    expect(p.log).toEqual(['stop', 'undo to before']);
  });

  it('a run going with every ship on water (the file edited before Start): it goes on, nothing rewritten', async () => {
    const p = page({ run: [ship('Own', 10)] });
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', null, null), [ISSUE]);
    expect(p.log).toEqual([]);
    expect(p.state.messages[0]).toContain('your run goes on');
  });

  it('a run going that Undo brought back from before the load: it goes on, the page goes back', async () => {
    const log: string[] = [];
    const earlier = kept('earlier', [ship('Mine', 10)], log);
    const p = page({ run: [ship('Mine', 10)], cameBack: earlier });
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', earlier, null), [ISSUE]);
    expect(p.log).toEqual(['undo to before']);
    expect(p.state.messages[0]).toContain('your run goes on; the page is back to before the load.');
  });

  it("traffic the CLI refuses: a run with it is the file's and is stopped, though every ship is on water", async () => {
    const traffic = [ship('Traffic 1', 10), ship('Traffic 2', 20)];
    const p = page({ run: [ship('Own', 10), ...traffic], refusedTraffic: traffic });
    const earlier = kept('earlier', [ship('Mine', 10)], p.log);
    const why = 'traffic.area: no start on water';
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', earlier, null), [why]);
    expect(p.log).toEqual(['stop', 'undo to before', 'offer earlier']);
    expect(p.state.messages[0]).toBe(
      `f.json was refused — ${why}. Found once the coastline was ready: the run started from it is stopped; the page is back to before the load (Undo brings back the run it replaced).`,
    );
  });

  it('…and a kept run with that traffic is not offered back', async () => {
    const traffic = [ship('Traffic 1', 10)];
    const p = page({ refusedTraffic: traffic });
    p.state.kept = kept('file run', [ship('Own', 10), ...traffic], p.log);
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', null, null), ['traffic']);
    expect(p.log).toEqual(['hide', 'undo to before']);
  });

  it('on water: nothing undone, the file goes on (its traffic again with the coastline)', async () => {
    const p = page({ run: fileShips });
    p.state.kept = kept('file run', fileShips, p.log);
    await lateLandAnswer(p.deps, file, 'f.json', 'Loaded', uncheckedLoad('before', null, null), []);
    expect(p.log).toEqual(['water']);
  });
});

describe('a run restored by a reload before its file was checked', () => {
  it('is stopped once the coastline finds a ship of it on land', async () => {
    const p = page({ run: fileShips });
    await checkRestoredRun(p.deps);
    expect(p.log).toEqual(['stop']);
    expect(p.state.messages[0]).toContain('Your restored run was refused — Other on land.');
  });

  it('goes on when all its ships are on water', async () => {
    const p = page({ run: [ship('Own', 10)] });
    await checkRestoredRun(p.deps);
    expect(p.log).toEqual([]);
  });
});
