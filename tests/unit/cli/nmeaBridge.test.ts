/**
 * The bridge as a user runs it: a child process (the npm script's command), a WebSocket client in
 * the page's place sending sentences, two TCP clients in the plotters' place and a UDP listener,
 * all on 127.0.0.1 with ports the OS picks.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { createSocket } from 'node:dgram';
import { connect, type Socket } from 'node:net';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { WebSocket } from 'ws';
import { frameSentence } from '../../../src/io/nmea/checksum';

const HOST = '127.0.0.1';
let child: ChildProcess;
let wsPort = 0;
let tcpPort = 0;
let stderr = '';
const udp = createSocket('udp4');
const udpLines: string[] = [];
/** The long-running bridge's stderr (its log) is kept in `stderr`. */
const onStderr = (proc: ChildProcess, text: string) => {
  if (proc === child || child === undefined) stderr += text;
};

/** Starts the bridge with `args` and resolves with its first stdout line (or rejects on exit). */
function startBridge(args: string[]): Promise<{ proc: ChildProcess; line: string }> {
  const proc = spawn(process.execPath, ['--import', 'tsx', 'src/cli/nmeaBridge.ts', ...args], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let err = '';
  return new Promise((resolve, reject) => {
    let out = '';
    proc.stdout?.on('data', (d: Buffer) => {
      out += d.toString();
      if (out.includes('\n')) resolve({ proc, line: out.split('\n')[0] });
    });
    proc.stderr?.on('data', (d: Buffer) => {
      err += d.toString();
      onStderr(proc, d.toString());
    });
    proc.on('exit', (code) => reject(new Error(`bridge exited ${code}: ${err}`)));
  });
}

function tcpClient(): Promise<{ socket: Socket; lines: string[] }> {
  return new Promise((resolve, reject) => {
    const lines: string[] = [];
    let buf = '';
    const socket = connect(tcpPort, HOST, () => resolve({ socket, lines }));
    socket.on('error', reject);
    socket.on('data', (d) => {
      buf += d.toString();
      const parts = buf.split('\r\n');
      buf = parts.pop() ?? '';
      lines.push(...parts);
    });
  });
}

async function until(cond: () => boolean, what: string, ms = 10_000): Promise<void> {
  const end = Date.now() + ms;
  while (!cond()) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}; bridge said: ${stderr}`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

beforeAll(async () => {
  await new Promise<void>((r) => udp.bind(0, HOST, r));
  udp.on('message', (m) => udpLines.push(m.toString()));
  const started = await startBridge([
    '--ws-port',
    '0',
    '--tcp-port',
    '0',
    '--udp',
    `${HOST}:${udp.address().port}`,
  ]);
  child = started.proc;
  const m = /ws:\/\/127\.0\.0\.1:(\d+) → TCP 127\.0\.0\.1:(\d+)/.exec(started.line);
  expect(m, started.line).not.toBeNull();
  wsPort = Number(m?.[1]);
  tcpPort = Number(m?.[2]);
}, 30_000);

afterAll(() => {
  child?.kill('SIGTERM');
  udp.close();
});

describe('nmea-bridge', () => {
  it('passes valid sentences from the WebSocket to every TCP client and UDP, drops bad ones', async () => {
    const a = await tcpClient();
    const b = await tcpClient();
    await until(() => (stderr.match(/connected \(2 connected\)/g) ?? []).length > 0, 'two clients');
    const ws = new WebSocket(`ws://${HOST}:${wsPort}`);
    await new Promise((r, j) => ws.once('open', r).once('error', j));
    const good = [
      frameSentence('HEHDT,123.4,T'),
      frameSentence('AIVDM,1,1,,A,15M67FC000G?ufbE`FepT@3n00Sa,0', '!'),
      frameSentence('TIROT,-12.5,A'),
    ];
    const bad = '$HEHDT,123.4,T*00';
    ws.send(`${good[0]}\r\n${bad}\r\n${good[1]}`);
    ws.send(good[2]);
    await until(() => a.lines.length >= 3 && b.lines.length >= 3 && udpLines.length >= 3, 'lines');
    expect(a.lines).toEqual(good);
    expect(b.lines).toEqual(good);
    expect(udpLines).toEqual(good.map((g) => g + '\r\n'));
    expect(stderr).toMatch(/rejected \(1 so far\): checksum 00 should be [0-9A-F]{2}: \$HEHDT/);
    ws.close();
    a.socket.destroy();
    b.socket.destroy();
  }, 30_000);

  it('refuses a port already in use with a clear message and exit code 2', async () => {
    await expect(startBridge(['--ws-port', '0', '--tcp-port', String(tcpPort)])).rejects.toThrow(
      /exited 2: .*TCP port \d+ on 127\.0\.0\.1 is already in use/,
    );
  }, 30_000);

  it('names a bad flag', async () => {
    await expect(startBridge(['--tcp-port', 'abc'])).rejects.toThrow(
      /exited 2: nmea-bridge: --tcp-port: must be a number/,
    );
  }, 30_000);
});

/** Opens a WebSocket as a page of `origin` would; resolves 'open' or the HTTP status that refused it. */
function pageSocket(port: number, origin: string): Promise<{ ws: WebSocket; result: 'open' | number }> {
  const ws = new WebSocket(`ws://${HOST}:${port}`, { origin });
  return new Promise((resolve) => {
    ws.once('open', () => resolve({ ws, result: 'open' }));
    ws.once('unexpected-response', (_req, res) => resolve({ ws, result: res.statusCode ?? 0 }));
    ws.once('error', () => {});
  });
}

describe('nmea-bridge: only the page’s own origins', () => {
  it('refuses a WebSocket from another web page (logged once), takes the dev/preview origins', async () => {
    const plotter = await tcpClient();
    for (let k = 0; k < 3; k++) {
      const evil = await pageSocket(wsPort, 'https://evil.example');
      expect(evil.result).toBe(403);
      evil.ws.terminate();
    }
    expect(stderr.match(/refused a WebSocket from the page origin https:\/\/evil\.example/g)).toHaveLength(1);
    for (const origin of ['http://localhost:5173', 'http://127.0.0.1:4173']) {
      const page = await pageSocket(wsPort, origin);
      expect(page.result, origin).toBe('open');
      page.ws.send(frameSentence('HEHDT,45.0,T'));
      await until(() => plotter.lines.length > 0, `a line from ${origin}`);
      plotter.lines.length = 0;
      page.ws.close();
    }
    for (const origin of ['http://localhost.evil.example:80', 'http://127.0.0.1:80.evil.example', 'null'])
      expect((await pageSocket(wsPort, origin)).result, origin).toBe(403);
    plotter.socket.destroy();
  }, 30_000);

  it('--allow-origin (repeatable) replaces the defaults; a bad one is named', async () => {
    const { proc, line } = await startBridge([
      '--ws-port',
      '0',
      '--tcp-port',
      '0',
      '--allow-origin',
      'https://mts.example',
      '--allow-origin=http://10.0.0.5:*',
    ]);
    try {
      const port = Number(/ws:\/\/127\.0\.0\.1:(\d+)/.exec(line)?.[1]);
      expect((await pageSocket(port, 'https://mts.example')).result).toBe('open');
      expect((await pageSocket(port, 'http://10.0.0.5:8080')).result).toBe('open');
      expect((await pageSocket(port, 'http://localhost:5173')).result).toBe(403);
    } finally {
      proc.kill('SIGTERM');
    }
    await expect(startBridge(['--allow-origin', 'mts.example/'])).rejects.toThrow(
      /exited 2: nmea-bridge: --allow-origin: must be an origin such as https:\/\/mts\.example/,
    );
  }, 30_000);

  it('says once that a stalled TCP client is not reading, not once per sentence', async () => {
    const stalled = await tcpClient();
    stalled.socket.pause(); // a plotter that stopped reading
    const before = stderr.length;
    const page = await pageSocket(wsPort, 'http://localhost:5173');
    expect(page.result).toBe('open');
    // Long sentences (AIS): the bytes pile up with fewer sentences to check.
    const ais = frameSentence('AIVDM,1,1,,A,15M67FC000G?ufbE`FepT@3n00Sa,0', '!');
    const batch = Array.from({ length: 10_000 }, () => ais).join('\r\n');
    for (let k = 0; k < 40; k++) page.ws.send(batch); // ≈ 20 MB: past the kernel's buffers and the bridge's 1 MB
    await until(
      () => /is not reading: disconnected/.test(stderr.slice(before)),
      'the stalled client cut off',
      60_000,
    );
    for (let k = 0; k < 5; k++) page.ws.send(batch);
    await until(() => /TCP client \S+ left/.test(stderr.slice(before)), 'its close', 30_000);
    await new Promise((r) => setTimeout(r, 300));
    expect(stderr.slice(before).match(/is not reading/g)).toHaveLength(1);
    page.ws.close();
    stalled.socket.destroy();
  }, 120_000);
});
