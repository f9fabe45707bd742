/**
 * `npm run nmea-bridge -- [--ws-port 10111] [--tcp-port 10110] [--host 127.0.0.1]
 * [--udp HOST:PORT] [--allow-origin ORIGIN]…`: the page sends its NMEA 0183 / AIS sentences over
 * WebSocket; plotters read them on the TCP port (and, with --udp, as UDP datagrams). Listens on
 * 127.0.0.1 unless --host says otherwise. Port 0 picks a free port; the ports in use are printed on
 * the first line. WebSockets are taken only from the page's origins: by default the dev and preview
 * servers on loopback (http://127.0.0.1:*, http://localhost:*); --allow-origin (repeatable) replaces them.
 */
import { UsageError, numberFlag, parseArgs } from './args';
import { startBridge } from './nmeaBridgeServer';

const USAGE =
  'usage: npm run nmea-bridge -- [--ws-port 10111] [--tcp-port 10110] [--host 127.0.0.1] [--udp HOST:PORT] [--allow-origin http://127.0.0.1:* …]';

function port(v: number | undefined, name: string, fallback: number): number {
  if (v === undefined) return fallback;
  if (!Number.isInteger(v) || v < 0 || v > 65535)
    throw new UsageError(`--${name}: must be a port number 0…65535 (got ${v})`);
  return v;
}

function udpTarget(v: string | true | undefined): { host: string; port: number } | undefined {
  if (v === undefined) return undefined;
  const m = typeof v === 'string' ? /^(.+):(\d+)$/.exec(v) : null;
  const p = m ? Number(m[2]) : NaN;
  if (!m || !(p >= 1 && p <= 65535))
    throw new UsageError(`--udp: must be HOST:PORT, e.g. 127.0.0.1:10112 (got ${String(v)})`);
  return { host: m[1].replace(/^\[(.*)\]$/, '$1'), port: p };
}

/** `--allow-origin` values: `scheme://host[:port]` or `scheme://host:*`. */
function allowOrigins(values: readonly string[] | undefined): readonly string[] | undefined {
  for (const v of values ?? [])
    if (!/^[a-z][a-z0-9+.-]*:\/\/[^/\s]+?(?::(?:\d+|\*))?$/i.test(v) || v.endsWith('/'))
      throw new UsageError(
        `--allow-origin: must be an origin such as https://mts.example or http://127.0.0.1:* (got ${v})`,
      );
  return values;
}

async function main(argv: readonly string[]): Promise<number> {
  let options;
  try {
    const args = parseArgs(argv, ['ws-port', 'tcp-port', 'host', 'udp'], ['help'], ['allow-origin']);
    if (args.flags.has('help')) {
      process.stdout.write(USAGE + '\n');
      return 0;
    }
    if (args.positional.length > 0) throw new UsageError(`unexpected argument ${args.positional[0]}`);
    const host = args.flags.get('host');
    options = {
      host: typeof host === 'string' ? host : '127.0.0.1',
      wsPort: port(numberFlag(args, 'ws-port'), 'ws-port', 10111),
      tcpPort: port(numberFlag(args, 'tcp-port'), 'tcp-port', 10110),
      udp: udpTarget(args.flags.get('udp')),
      allowOrigins: allowOrigins(args.lists.get('allow-origin')),
      log: (line: string) => process.stderr.write(`nmea-bridge: ${line}\n`),
    };
  } catch (e) {
    process.stderr.write(`nmea-bridge: ${(e as Error).message}\n${USAGE}\n`);
    return 2;
  }
  try {
    const bridge = await startBridge(options);
    const udp = options.udp ? `, UDP to ${options.udp.host}:${options.udp.port}` : '';
    process.stdout.write(
      `nmea-bridge: WebSocket ws://${options.host}:${bridge.wsPort} → TCP ${options.host}:${bridge.tcpPort}${udp}\n`,
    );
    const stop = () => {
      void bridge.close().then(() => process.exit(0));
    };
    process.on('SIGINT', stop);
    process.on('SIGTERM', stop);
    return -1; // keeps running
  } catch (e) {
    process.stderr.write(`nmea-bridge: ${(e as Error).message}\n`);
    return 2;
  }
}

void main(process.argv.slice(2)).then((code) => {
  if (code >= 0) process.exitCode = code;
});
