/**
 * An append-only byte stream in chunks, read back in order: the storage of the compact run
 * records (trackRowStore.ts, ownSamples.ts). Chunks start small and double up to 64 KB, so a
 * stream of a few rows wastes little and a long one never copies what it already holds.
 */
/** Bytes in a ship's first chunk; chunks double up to MAX_CHUNK (little slack for many small ships). */
const FIRST_CHUNK = 64;
const MAX_CHUNK = 1 << 16;

/** An append-only byte stream in chunks, read back in order. */
export class Bytes {
  chunks: Uint8Array[] = [];
  private cur = new Uint8Array(FIRST_CHUNK);
  private pos = 0;
  private total = 0;

  get byteLength(): number {
    return this.total;
  }

  /** Bytes held, with the last chunk's free space. */
  get capacity(): number {
    return this.chunks.reduce((a, c) => a + c.length, 0) + this.cur.length;
  }

  /** A non-negative integer below 2^53, 7 bits a byte. */
  writeVarint(z: number): void {
    while (z >= 128) {
      this.byte(z % 128 | 128);
      z = Math.floor(z / 128);
    }
    this.byte(z);
  }

  /** One byte, 0…255. */
  byte(b: number): void {
    if (this.pos === this.cur.length) {
      this.chunks.push(this.cur);
      this.cur = new Uint8Array(Math.min(MAX_CHUNK, Math.max(FIRST_CHUNK, this.total)));
      this.pos = 0;
    }
    this.cur[this.pos++] = b;
    this.total++;
  }

  /** The chunks written so far, the last one trimmed to its bytes. */
  view(): Uint8Array[] {
    return [...this.chunks, this.cur.subarray(0, this.pos)];
  }
}

/** Reads a Bytes' varints back in order. */
export class BytesReader {
  private k = 0;
  private pos = 0;
  constructor(private readonly chunks: Uint8Array[]) {}

  readByte(): number {
    while (this.pos >= this.chunks[this.k].length) {
      this.k++;
      this.pos = 0;
    }
    return this.chunks[this.k][this.pos++];
  }

  readVarint(): number {
    let z = 0;
    let scale = 1;
    for (;;) {
      while (this.pos >= this.chunks[this.k].length) {
        this.k++;
        this.pos = 0;
      }
      const b = this.chunks[this.k][this.pos++];
      z += (b & 127) * scale;
      if (b < 128) return z;
      scale *= 128;
    }
  }
}
