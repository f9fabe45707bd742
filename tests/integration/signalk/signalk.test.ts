/**
 * The simulator's sentences through the bridge into a REAL Signal K server (npm signalk-server,
 * installed only here: tests/integration/signalk/package.json), whose NMEA 0183 "TCP client"
 * input reads the bridge's TCP port as it would a multiplexer's; then the server's REST API is
 * asked for the own ship's navigation.position and navigation.headingTrue and for the AIS target.
 * Everything listens on 127.0.0.1 only (the server through loopbackOnly.mjs). Bounded: every wait
 * has a deadline and both child processes are killed at the end.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { WebSocket } from 'ws';
import { simMmsi } from '../../../src/io/nmea/mmsi';
import { NmeaScheduler } from '../../../src/io/nmea/scheduler';
import { buildWorld, loadScenario } from '../../../src/io/scenario';
import type { ShipSnapshot } from '../../../src/sim/ship';
import { degToRad } from '../../../src/units/units';

const HOST = '127.0.0.1';
const HERE = 'tests/integration/signalk';
const children: ChildProcess[] = [];
const logs = new Map<ChildProcess, string>();
const configDir = mkdtempSync(join(tmpdir(), 'mts-signalk-'));

function start(args: string[], env: NodeJS.ProcessEnv = {}): ChildProcess {
  const proc = spawn(process.execPath, args, {
    stdio: ['ignore', 'pipe', 'pipe'],
    env: { ...process.env, ...env },
  });
  children.push(proc);
  logs.set(proc, '');
  const keep = (d: Buffer) => logs.set(proc, (logs.get(proc) ?? '') + d.toString());
  proc.stdout?.on('data', keep);
  proc.stderr?.on('data', keep);
  return proc;
}

async function until<T>(what: string, ms: number, probe: () => Promise<T | undefined>): Promise<T> {
  const end = Date.now() + ms;
  for (;;) {
    const v = await probe().catch(() => undefined);
    if (v !== undefined) return v;
    if (Date.now() > end) {
      const all = [...logs.values()].map((l) => l.slice(-1500)).join('\n---\n');
      throw new Error(`timed out after ${ms} ms waiting for ${what}; output:\n${all}`);
    }
    await new Promise((r) => setTimeout(r, 250));
  }
}

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, HOST, () => {
      const addr = s.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      s.close(() => resolve(port));
    });
  });
}

async function getJson(url: string): Promise<unknown> {
  const r = await fetch(url);
  return r.ok ? r.json() : undefined;
}

afterAll(() => {
  for (const c of children) if (c.exitCode === null) c.kill('SIGKILL');
  rmSync(configDir, { recursive: true, force: true });
});

describe('Signal K server reads the simulated ship and its traffic from the bridge', () => {
  it('navigation.position, navigation.headingTrue and the AIS target', async () => {
    const bridge = start(['--import', 'tsx', 'src/cli/nmeaBridge.ts', '--ws-port', '0', '--tcp-port', '0']);
    const ports = await until('the bridge', 20_000, async () => {
      const m = /ws:\/\/127\.0\.0\.1:(\d+) → TCP 127\.0\.0\.1:(\d+)/.exec(logs.get(bridge) ?? '');
      return m ? { ws: Number(m[1]), tcp: Number(m[2]) } : undefined;
    });
    const httpPort = await freePort();
    writeFileSync(
      join(configDir, 'settings.json'),
      JSON.stringify({
        interfaces: {
          'nmea-tcp': false,
          tcp: false,
          appstore: false,
          mfd_webapp: false,
          playground: false,
          wasm: false,
          logfiles: false,
          webapps: false,
        },
        mdns: false,
        ssl: false,
        pipedProviders: [
          {
            id: 'mts-bridge',
            enabled: true,
            pipeElements: [
              {
                type: 'providers/simple',
                options: {
                  logging: false,
                  type: 'NMEA0183',
                  subOptions: { type: 'tcp', host: HOST, port: ports.tcp, validateChecksum: true },
                },
              },
            ],
          },
        ],
      }),
    );
    const t0 = Date.now();
    start(
      [
        '--import',
        `./${HERE}/loopbackOnly.mjs`,
        `${HERE}/node_modules/signalk-server/bin/signalk-server`,
        '-c',
        configDir,
      ],
      { PORT: String(httpPort), SIGNALK_DISABLE_SERVER_UPDATES: 'true' },
    );
    const api = `http://${HOST}:${httpPort}/signalk/v1/api`;
    await until('the Signal K REST API', 60_000, () => getJson(`${api}/`));
    const startedMs = Date.now() - t0;

    // The crossing, own ship turning to starboard: 3 simulated seconds per poll of the REST API.
    const world = buildWorld(loadScenario(readFileSync('examples/encounter-crossing.json', 'utf8')));
    world.setRudderCommand(0, degToRad(10));
    const scheduler = new NmeaScheduler();
    const ws = new WebSocket(`ws://${HOST}:${ports.ws}`);
    await new Promise((r, j) => ws.once('open', r).once('error', j));
    let lastOwn: ShipSnapshot | undefined;
    let lastTarget: ShipSnapshot | undefined;
    const mmsi = simMmsi(1);
    const target = `${api}/vessels/urn:mrn:imo:mmsi:${mmsi}`;
    const sendSimulatedSeconds = (seconds: number) => {
      for (let k = 0; k < seconds * 20; k++) {
        const snap = world.snapshot();
        const lines = scheduler.update(snap);
        if (lines.some((l) => l.startsWith('$GPRMC'))) lastOwn = snap.ships[0];
        if (lines.some((l) => l.startsWith('!AIVDM,1'))) lastTarget = snap.ships[1];
        if (lines.length > 0) ws.send(lines.join('\r\n'));
        world.step();
      }
    };
    // At least a simulated minute, so the own ship has turned away from its start heading.
    await until('own ship and AIS target in Signal K', 60_000, async () => {
      sendSimulatedSeconds(3);
      const own = (await getJson(`${api}/vessels/self/navigation/position`)) as object | undefined;
      const t = (await getJson(`${target}/name`)) as { value?: string } | string | undefined;
      return own && t && world.tS >= 60 ? true : undefined;
    });
    // Let the last sentences arrive, then compare with what was sent last.
    ws.close();
    await new Promise((r) => setTimeout(r, 1500));
    const pos = (await getJson(`${api}/vessels/self/navigation/position`)) as {
      value: { latitude: number; longitude: number };
    };
    const hdg = (await getJson(`${api}/vessels/self/navigation/headingTrue`)) as { value: number };
    const t = (await getJson(target)) as {
      mmsi: string;
      name: string;
      navigation: { position: { value: { latitude: number; longitude: number } } };
      design: { length: { value: { overall: number } }; beam: { value: number } };
    };
    const own = lastOwn as ShipSnapshot;
    const crosser = lastTarget as ShipSnapshot;
    expect(Math.abs(pos.value.latitude - own.latDeg)).toBeLessThan(1e-6);
    expect(Math.abs(pos.value.longitude - own.lngDeg)).toBeLessThan(1e-6);
    const hdgErrDeg = Math.abs((((hdg.value * 180) / Math.PI - own.headingDeg + 540) % 360) - 180);
    expect(hdgErrDeg).toBeLessThanOrEqual(0.05 + 1e-9);
    expect(own.headingDeg).toBeGreaterThan(1); // it did turn: not the start heading
    expect(t.mmsi).toBe(String(mmsi));
    expect(t.name).toBe('CROSSER');
    expect(Math.abs(t.navigation.position.value.latitude - crosser.latDeg)).toBeLessThan(1 / 600_000);
    expect(Math.abs(t.navigation.position.value.longitude - crosser.lngDeg)).toBeLessThan(1 / 600_000);
    expect(t.design.length.value.overall).toBe(crosser.lengthM);
    expect(t.design.beam.value).toBe(crosser.breadthM);
    process.stdout.write(
      `Signal K ${'2.23.0'} up in ${startedMs} ms; own at t=${own.tS.toFixed(2)} s ` +
        `(${own.latDeg.toFixed(6)}, ${own.lngDeg.toFixed(6)}) hdg ${own.headingDeg.toFixed(2)}°; ` +
        `target ${mmsi} at t=${crosser.tS.toFixed(2)} s\n`,
    );
  });
});
