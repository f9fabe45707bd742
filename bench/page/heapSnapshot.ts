/**
 * Heap snapshots for bench:page --long --heap-snapshots: what the page holds, by owner, so the
 * hour-0 and end-of-run heaps can be compared structure by structure instead of guessed at.
 *
 * A snapshot (CDP HeapProfiler.takeHeapSnapshot, the format DevTools reads) is summarised by
 * walking the retainer graph breadth-first from its root (weak edges aside), so each object gets
 * its shortest retaining path, as DevTools' "distance"; every object's own size is then added to
 * a label made of the nearest named owners on that path — `Class.field` links whose holder is a
 * real object, not an array, an array's elements or V8's internals — e.g. all the strings and
 * element stores under a recorder's `rows` arrays add up under `ShipRows.rows < TrackRecorder.ships`.
 * Self sizes include array-buffer backing stores (native nodes), which JSHeapUsedSize leaves out.
 */
import { writeFileSync } from 'node:fs';
import type { CDPSession } from '@playwright/test';

export interface HeapSummary {
  /** Sum of every node's self size, bytes. */
  readonly totalBytes: number;
  /** Bytes and node count by owner label. */
  readonly byOwner: Map<string, { bytes: number; count: number }>;
}

interface RawSnapshot {
  snapshot: {
    meta: {
      node_fields: string[];
      node_types: [string[], ...unknown[]];
      edge_fields: string[];
      edge_types: [string[], ...unknown[]];
    };
  };
  nodes: number[];
  edges: number[];
  strings: string[];
}

/** Takes a snapshot (after a forced GC), writes it to `path` (DevTools opens it) and summarises it. */
export async function takeHeapSnapshot(cdp: CDPSession, path: string): Promise<HeapSummary> {
  const chunks: string[] = [];
  const onChunk = (e: { chunk: string }) => void chunks.push(e.chunk);
  cdp.on('HeapProfiler.addHeapSnapshotChunk', onChunk);
  try {
    await cdp.send('HeapProfiler.enable');
    await cdp.send('HeapProfiler.collectGarbage');
    await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
  } finally {
    cdp.off('HeapProfiler.addHeapSnapshotChunk', onChunk);
  }
  const text = chunks.join('');
  writeFileSync(path, text);
  return summarizeHeapSnapshot(JSON.parse(text) as RawSnapshot);
}

/** Owner labels: up to this many named links, nearest first. */
const OWNER_DEPTH = 2;

export function summarizeHeapSnapshot(raw: RawSnapshot, depth = OWNER_DEPTH): HeapSummary {
  const { meta } = raw.snapshot;
  const nf = meta.node_fields.length;
  const ef = meta.edge_fields.length;
  const nType = meta.node_fields.indexOf('type');
  const nName = meta.node_fields.indexOf('name');
  const nSize = meta.node_fields.indexOf('self_size');
  const nEdges = meta.node_fields.indexOf('edge_count');
  const eType = meta.edge_fields.indexOf('type');
  const eName = meta.edge_fields.indexOf('name_or_index');
  const eTo = meta.edge_fields.indexOf('to_node');
  const nodeTypes = meta.node_types[0];
  const edgeTypes = meta.edge_types[0];
  const { nodes, edges, strings } = raw;
  const count = nodes.length / nf;

  const firstEdge = new Uint32Array(count + 1);
  for (let i = 0, e = 0; i < count; i++) {
    firstEdge[i] = e;
    e += nodes[i * nf + nEdges] * ef;
    firstEdge[i + 1] = e;
  }
  // Breadth-first from the root (node 0): parent node and the edge it was reached by.
  const parent = new Int32Array(count).fill(-1);
  const viaEdge = new Int32Array(count).fill(-1);
  const queue = new Int32Array(count);
  let head = 0;
  let tail = 0;
  queue[tail++] = 0;
  parent[0] = 0;
  while (head < tail) {
    const i = queue[head++];
    for (let e = firstEdge[i]; e < firstEdge[i + 1]; e += ef) {
      const t = edgeTypes[edges[e + eType]];
      if (t === 'weak' || t === 'shortcut') continue;
      const to = edges[e + eTo] / nf;
      if (parent[to] !== -1) continue;
      parent[to] = i;
      viaEdge[to] = e;
      queue[tail++] = to;
    }
  }

  const typeOf = (i: number) => nodeTypes[nodes[i * nf + nType]];
  const nameOf = (i: number) => strings[nodes[i * nf + nName]];
  /** A holder whose field names say what a structure is (not an array, elements store or internals). */
  const named = (i: number) => {
    const t = typeOf(i);
    if (t !== 'object' && t !== 'closure') return false;
    const n = nameOf(i);
    return n !== 'Array' && n !== 'system / Context' && !n.startsWith('(');
  };
  const edgeLabel = (e: number) => {
    const t = edgeTypes[edges[e + eType]];
    const v = edges[e + eName];
    return t === 'element' || t === 'hidden' ? `[${v}]` : strings[v];
  };

  const byOwner = new Map<string, { bytes: number; count: number }>();
  let totalBytes = 0;
  for (let i = 0; i < count; i++) {
    const size = nodes[i * nf + nSize];
    totalBytes += size;
    if (parent[i] === -1) {
      add(byOwner, '(unreachable from the root)', size);
      continue;
    }
    // The nearest named links on the shortest path, e.g. "ShipRows.rows < TrackRecorder.ships".
    const links: string[] = [];
    let n = i;
    let guard = 0;
    while (n !== 0 && links.length < depth && guard++ < 64) {
      const p = parent[n];
      if (named(p)) links.push(`${nameOf(p)}.${edgeLabel(viaEdge[n])}`);
      n = p;
    }
    const label = links.length ? links.join(' < ') : `(${typeOf(i)}) ${nameOf(i).slice(0, 40)}`;
    add(byOwner, label, size);
  }
  return { totalBytes, byOwner };
}

function add(m: Map<string, { bytes: number; count: number }>, k: string, bytes: number): void {
  const v = m.get(k);
  if (v) {
    v.bytes += bytes;
    v.count++;
  } else m.set(k, { bytes, count: 1 });
}

/** The owners that grew (or shrank) most from `a` to `b`, as a table (MB and node counts). */
export function formatHeapDiff(
  aLabel: string,
  a: HeapSummary,
  bLabel: string,
  b: HeapSummary,
  top = 25,
): string {
  const keys = new Set([...a.byOwner.keys(), ...b.byOwner.keys()]);
  const rows = [...keys]
    .map((k) => {
      const x = a.byOwner.get(k) ?? { bytes: 0, count: 0 };
      const y = b.byOwner.get(k) ?? { bytes: 0, count: 0 };
      return { k, x, y, d: y.bytes - x.bytes };
    })
    .sort((p, q) => Math.abs(q.d) - Math.abs(p.d))
    .slice(0, top);
  const mb = (n: number) => (n / 1048576).toFixed(2);
  const lines = rows.map(
    (r) =>
      `${mb(r.x.bytes).padStart(8)} ${mb(r.y.bytes).padStart(8)} ${(r.d >= 0 ? '+' : '') + mb(r.d)}`.padEnd(
        30,
      ) + `${String(r.x.count).padStart(8)} ${String(r.y.count).padStart(8)}  ${r.k}`,
  );
  return (
    `Heap snapshot, by owner (self sizes incl. array buffers; MB ${aLabel} → ${bLabel}, change; nodes ${aLabel} → ${bLabel}):\n` +
    `  total ${mb(a.totalBytes)} → ${mb(b.totalBytes)} MB\n  ` +
    lines.join('\n  ')
  );
}
