import type { Mask } from '../types.ts';
import type { RunList } from '../mask/pushRun.ts';

/**
 * The mask's pixel runs, labelled into connected pieces: foreground runs 8-connected, background runs
 * 4-connected (the usual dual pair, so a diagonal step of foreground closes a hole).
 * Run `k` covers pixels `start[k] .. end[k] - 1` of row `row[k]`; runs of row `y` are
 * `rowStart[y] .. rowStart[y + 1] - 1`, alternating foreground and background; `value[k]` is 1 for
 * foreground; `root[k]` is the id of its piece (the id of one of the piece's runs).
 */
export interface MaskRuns {
  readonly count: number;
  readonly start: Int32Array;
  readonly end: Int32Array;
  readonly row: Int32Array;
  readonly value: Uint8Array;
  readonly rowStart: Int32Array;
  readonly root: Int32Array;
}

/**
 * Splits every row of `mask` into runs of equal value and labels them by union-find: one linear pass
 * over the bytes (four at a time where a 32-bit word is uniform), then work proportional to the runs.
 * Given the mask's foreground runs (`foreground`, e.g. those it was painted from), it skips the pass
 * over the bytes and works from them alone, with the same result.
 * @param mask The binary mask (nonzero = foreground).
 * @param foreground Optional: the mask's foreground runs (see the mask step's `RunList`: row, first
 *   column, end column exclusive; sorted by row then column), exactly its nonzero pixels.
 * @returns The labelled runs; see `MaskRuns` for the layout.
 * @example labelRuns(mask).count
 */
export function labelRuns(mask: Mask, foreground?: RunList): MaskRuns {
  const { width: w, height: h, data } = mask;
  const runs = foreground ? runsOfList(foreground, w, h) : extractRuns(data, w, h);
  const parent = new Int32Array(runs.count);
  for (let k = 0; k < runs.count; k++) parent[k] = k;
  for (let y = 1; y < h; y++) uniteRows(runs, parent, runs.rowStart[y - 1], runs.rowStart[y], runs.rowStart[y + 1]);
  for (let k = 0; k < runs.count; k++) parent[k] = find(parent, k);
  return { ...runs, root: parent };
}

interface RawRuns {
  count: number;
  start: Int32Array;
  end: Int32Array;
  row: Int32Array;
  value: Uint8Array;
  rowStart: Int32Array;
}

function extractRuns(data: Uint8Array, w: number, h: number): RawRuns {
  let cap = Math.max(64, 4 * h);
  let start: Int32Array = new Int32Array(cap);
  let end: Int32Array = new Int32Array(cap);
  let value: Uint8Array = new Uint8Array(cap);
  const rowStart = new Int32Array(h + 1);
  const off = data.byteOffset & 3;
  // Words are read only where four bytes of a row start at a 4-aligned address of the buffer.
  const words = new Uint32Array(data.buffer, data.byteOffset - off, (data.length + off) >> 2);
  let count = 0;
  for (let y = 0; y < h; y++) {
    rowStart[y] = count;
    const rowBegin = y * w;
    const rowEnd = rowBegin + w;
    let cur = data[rowBegin] !== 0 ? 1 : 0;
    let runBegin = rowBegin;
    let i = rowBegin + 1;
    while (i < rowEnd) {
      if (((i + off) & 3) === 0) {
        const uniform = cur === 1 ? 0x01010101 : 0;
        while (i + 4 <= rowEnd && words[(i + off) >> 2] === uniform) i += 4;
        if (i >= rowEnd) break;
      }
      const v = data[i] !== 0 ? 1 : 0;
      if (v !== cur) {
        if (count + 2 > cap) {
          cap *= 2;
          start = grow(start, cap);
          end = grow(end, cap);
          const nv = new Uint8Array(cap);
          nv.set(value);
          value = nv;
        }
        start[count] = runBegin - rowBegin;
        end[count] = i - rowBegin;
        value[count++] = cur;
        runBegin = i;
        cur = v;
      }
      i++;
    }
    if (count + 1 > cap) {
      cap *= 2;
      start = grow(start, cap);
      end = grow(end, cap);
      const nv = new Uint8Array(cap);
      nv.set(value);
      value = nv;
    }
    start[count] = runBegin - rowBegin;
    end[count] = w;
    value[count++] = cur;
  }
  rowStart[h] = count;
  const row = new Int32Array(count);
  for (let y = 0; y < h; y++) row.fill(y, rowStart[y], rowStart[y + 1]);
  return { count, start: start.subarray(0, count), end: end.subarray(0, count), row, value: value.subarray(0, count), rowStart };
}

/** `extractRuns`' result from the foreground runs alone: each row's background runs are the gaps between them. */
function runsOfList(list: RunList, w: number, h: number): RawRuns {
  const { runs: fg, runCount } = list;
  // A row holds at most one more background run than foreground runs.
  const cap = 2 * runCount + h;
  const start = new Int32Array(cap);
  const end = new Int32Array(cap);
  const value = new Uint8Array(cap);
  const rowStart = new Int32Array(h + 1);
  let count = 0;
  let k = 0;
  for (let y = 0; y < h; y++) {
    rowStart[y] = count;
    let x = 0; // end of what this row has so far
    while (k < runCount && fg[4 * k] === y) {
      const x0 = fg[4 * k + 1];
      const x1 = fg[4 * k + 2];
      k++;
      if (x1 <= x0) continue;
      if (count > rowStart[y] && x0 === x && value[count - 1] === 1) {
        end[count - 1] = x1; // touching runs make one
      } else {
        if (x0 > x) {
          start[count] = x;
          end[count] = x0;
          value[count++] = 0;
        }
        start[count] = x0;
        end[count] = x1;
        value[count++] = 1;
      }
      x = x1;
    }
    if (x < w) {
      start[count] = x;
      end[count] = w;
      value[count++] = 0;
    }
  }
  rowStart[h] = count;
  const row = new Int32Array(count);
  for (let y = 0; y < h; y++) row.fill(y, rowStart[y], rowStart[y + 1]);
  return { count, start: start.subarray(0, count), end: end.subarray(0, count), row, value: value.subarray(0, count), rowStart };
}

/**
 * Unites the runs of two consecutive rows: equal-valued runs that overlap are connected; foreground
 * runs that only touch diagonally (one ends where the other starts) are connected too.
 */
function uniteRows(runs: RawRuns, parent: Int32Array, a0: number, b0: number, b1: number): void {
  const { end, value } = runs;
  let i = a0;
  let j = b0;
  const a1 = b0;
  while (i < a1 && j < b1) {
    if (value[i] === value[j]) union(parent, i, j);
    const ei = end[i];
    const ej = end[j];
    if (ei < ej) i++;
    else if (ej < ei) j++;
    else {
      // Both end at the same column: the diagonal pairs across it are the only ones the sweep skips.
      if (value[i] !== value[j]) {
        if (value[i] === 1 && j + 1 < b1) union(parent, i, j + 1);
        if (value[j] === 1 && i + 1 < a1) union(parent, i + 1, j);
      }
      i++;
      j++;
    }
  }
}

function find(parent: Int32Array, k: number): number {
  while (parent[k] !== k) {
    parent[k] = parent[parent[k]];
    k = parent[k];
  }
  return k;
}

function union(parent: Int32Array, a: number, b: number): void {
  const ra = find(parent, a);
  const rb = find(parent, b);
  // The smaller id becomes the root, so a piece's root is its first run in raster order.
  if (ra < rb) parent[rb] = ra;
  else if (rb < ra) parent[ra] = rb;
}

function grow(a: Int32Array, cap: number): Int32Array {
  const b = new Int32Array(cap);
  b.set(a);
  return b;
}
