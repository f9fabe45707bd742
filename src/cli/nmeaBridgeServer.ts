/**
 * The NMEA bridge's servers: a WebSocket server the page sends sentences to, and a TCP server
 * that passes every valid sentence (CR LF terminated) to any number of clients, as a plotter
 * expects from a network multiplexer (OpenCPN: "Network, TCP, port 10110"); optionally each
 * sentence also goes out as one UDP datagram. Invalid lines are dropped and reported, never sent.
 */
import { createSocket, type Socket as UdpSocket } from 'node:dgram';
import { createServer, type Server, type Socket } from 'node:net';
import { WebSocketServer } from 'ws';
import { sentenceProblem, splitSentences } from '../io/nmea/sentenceCheck';

export interface BridgeOptions {
  readonly host: string;
  readonly wsPort: number;
  readonly tcpPort: number;
  readonly udp?: { readonly host: string; readonly port: number };
  /**
   * Page origins a WebSocket may come from: exact (`https://mts.example`) or any port
   * (`http://127.0.0.1:*`). Default DEFAULT_ALLOWED_ORIGINS. A client that sends no Origin is not
   * a web page (browsers always send one) and is let in.
   */
  readonly allowOrigins?: readonly string[];
  readonly log: (line: string) => void;
}

/** The page's own origins: the dev server and the preview on loopback, any port. */
export const DEFAULT_ALLOWED_ORIGINS: readonly string[] = ['http://127.0.0.1:*', 'http://localhost:*'];

/** Whether `origin` matches one of `patterns` (exact, or `scheme://host:*` for any port). */
export function originAllowed(origin: string, patterns: readonly string[]): boolean {
  return patterns.some((p) =>
    p.endsWith(':*')
      ? origin === p.slice(0, -2) ||
        (origin.startsWith(p.slice(0, -1)) && /^\d+$/.test(origin.slice(p.length - 1)))
      : origin === p,
  );
}

export interface Bridge {
  readonly wsPort: number;
  readonly tcpPort: number;
  readonly stats: { sentences: number; rejected: number };
  close(): Promise<void>;
}

/** A TCP client further behind than this is cut off (a stalled plotter must not grow memory). */
const MAX_CLIENT_BACKLOG_BYTES = 1 << 20;

function listen(server: Server | WebSocketServer, port: number, host: string, what: string) {
  return new Promise<number>((resolve, reject) => {
    const fail = (e: NodeJS.ErrnoException) =>
      reject(
        new Error(
          e.code === 'EADDRINUSE'
            ? `${what} port ${port} on ${host} is already in use (is another bridge running?)`
            : `${what} cannot listen on ${host}:${port}: ${e.message}`,
        ),
      );
    server.once('error', fail);
    const onListening = () => {
      server.off('error', fail);
      const addr = server.address();
      resolve(typeof addr === 'object' && addr ? addr.port : port);
    };
    if (server instanceof WebSocketServer) server.once('listening', onListening);
    else server.listen(port, host, onListening);
  });
}

export async function startBridge(o: BridgeOptions): Promise<Bridge> {
  const clients = new Set<Socket>();
  const stats = { sentences: 0, rejected: 0 };
  let udp: UdpSocket | null = null;
  if (o.udp) udp = createSocket(o.udp.host.includes(':') ? 'udp6' : 'udp4');

  const tcp = createServer((socket) => {
    const who = `${socket.remoteAddress}:${socket.remotePort}`;
    clients.add(socket);
    o.log(`TCP client ${who} connected (${clients.size} connected)`);
    socket.on('data', () => {}); // plotters may talk; nothing to do with it
    socket.on('error', () => {});
    socket.on('close', () => {
      clients.delete(socket);
      o.log(`TCP client ${who} left (${clients.size} connected)`);
    });
  });
  const tcpPort = await listen(tcp, o.tcpPort, o.host, 'TCP');

  const broadcast = (line: string) => {
    stats.sentences++;
    const data = line + '\r\n';
    for (const c of clients) {
      if (c.writableLength > MAX_CLIENT_BACKLOG_BYTES) {
        // Out of the set at once: its 'close' comes later, and every sentence until then would say it again.
        clients.delete(c);
        o.log(`TCP client ${c.remoteAddress}:${c.remotePort} is not reading: disconnected`);
        c.destroy();
        continue;
      }
      c.write(data);
    }
    if (udp && o.udp) udp.send(data, o.udp.port, o.udp.host);
  };

  const allowed = o.allowOrigins ?? DEFAULT_ALLOWED_ORIGINS;
  const refusedOrigins = new Set<string>();
  const wss = new WebSocketServer({
    host: o.host,
    port: o.wsPort,
    // Any web page the user has open could otherwise connect and reach every plotter.
    verifyClient: (
      { origin }: { origin?: string },
      answer: (ok: boolean, code?: number, message?: string) => void,
    ) => {
      if (origin === undefined || originAllowed(origin, allowed)) return answer(true);
      if (!refusedOrigins.has(origin)) {
        refusedOrigins.add(origin);
        o.log(
          `refused a WebSocket from the page origin ${origin} (allowed: ${allowed.join(', ')}; add one with --allow-origin); further ones from it are refused silently`,
        );
      }
      answer(false, 403, 'origin not allowed');
    },
  });
  const wsPort = await listen(wss, o.wsPort, o.host, 'WebSocket').catch(async (e: unknown) => {
    await new Promise((r) => tcp.close(r));
    throw e;
  });
  wss.on('connection', (ws, req) => {
    const who = `${req.socket.remoteAddress}:${req.socket.remotePort}`;
    o.log(`page ${who} connected`);
    ws.on('message', (data, isBinary) => {
      if (isBinary) {
        stats.rejected++;
        o.log(`page ${who}: binary message ignored (send sentences as text)`);
        return;
      }
      for (const line of splitSentences(data.toString())) {
        const problem = sentenceProblem(line);
        if (problem) {
          stats.rejected++;
          // The first few, then every 100th: a broken sender must not flood the log.
          if (stats.rejected <= 5 || stats.rejected % 100 === 0)
            o.log(`rejected (${stats.rejected} so far): ${problem}: ${line.slice(0, 90)}`);
        } else broadcast(line);
      }
    });
    ws.on('close', () => o.log(`page ${who} disconnected`));
    ws.on('error', () => {});
  });

  return {
    wsPort,
    tcpPort,
    stats,
    async close() {
      for (const c of clients) c.destroy();
      for (const ws of wss.clients) ws.terminate();
      await Promise.all([new Promise((r) => wss.close(r)), new Promise((r) => tcp.close(r))]);
      udp?.close();
    },
  };
}
