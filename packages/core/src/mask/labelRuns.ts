import type { RunList } from './pushRun.ts';

/** Connected pieces of a set of pixels, stored as its horizontal runs. */
export interface Components {
  /** Number of pieces; piece ids are `0 .. count - 1`. */
  readonly count: number;
  /** Number of runs. */
  readonly runCount: number;
  /**
   * Four Int32 per run, run `k` at `[4k .. 4k + 3]`: row `y`, first column `x0`, end column `x1`
   * (exclusive), piece id. Sorted by row, then by column. Image pixels, origin top-left.
   */
  readonly runs: Int32Array;
  /** Area in pixels of each piece, indexed by piece id. */
  readonly areas: Float64Array;
  /** Per piece, 1 when one of its pixels lies on the picture's border, else 0. */
  readonly touchesBorder: Uint8Array;
}

/**
 * Groups runs into connected pieces by union-find over the runs of consecutive rows, writing each
 * run's piece id into its fourth slot (in place).
 * @param list Runs sorted by row then column (see `RunList`).
 * @param connectivity 8 (diagonal neighbours join) or 4.
 * @example labelRuns(list, width, height, 8).count // number of 8-connected pieces
 */
export function labelRuns(list: RunList, width: number, height: number, connectivity: 4 | 8): Components {
  const { runs, runCount } = list;
  const parent = new Int32Array(runCount);
  // Diagonal touching counts as overlap for 8-connectivity: widen the test by one column.
  const reach = connectivity === 8 ? 1 : 0;
  let prevStart = 0; // first run of the row above the current one
  let prevEnd = 0; // end (exclusive) of the runs of the row above
  let curRow = -1;
  let curStart = 0;
  for (let k = 0; k < runCount; k++) {
    const y = runs[4 * k];
    if (y !== curRow) {
      // Only the row just above can touch this one.
      prevStart = y === curRow + 1 ? curStart : k;
      prevEnd = k;
      curRow = y;
      curStart = k;
    }
    parent[k] = k;
    const x0 = runs[4 * k + 1];
    const x1 = runs[4 * k + 2];
    for (let j = prevStart; j < prevEnd; j++) {
      if (runs[4 * j + 2] + reach <= x0) {
        prevStart = j + 1; // sorted runs: this one cannot touch later runs of this row either
        continue;
      }
      if (runs[4 * j + 1] >= x1 + reach) break;
      union(parent, k, j);
    }
  }
  return finish(runs, parent, runCount, width, height);
}

function find(parent: Int32Array, i: number): number {
  let r = i;
  while (parent[r] !== r) r = parent[r];
  while (parent[i] !== r) {
    const next = parent[i];
    parent[i] = r;
    i = next;
  }
  return r;
}

function union(parent: Int32Array, a: number, b: number): void {
  const ra = find(parent, a);
  const rb = find(parent, b);
  // The smaller index becomes the root, so a root always comes before its members in `finish`.
  if (ra < rb) parent[rb] = ra;
  else if (rb < ra) parent[ra] = rb;
}

function finish(runs: Int32Array, parent: Int32Array, runCount: number, width: number, height: number): Components {
  const pieceOf = new Int32Array(runCount);
  let count = 0;
  for (let k = 0; k < runCount; k++) {
    const r = find(parent, k);
    pieceOf[k] = r === k ? count++ : pieceOf[r];
    runs[4 * k + 3] = pieceOf[k];
  }
  const areas = new Float64Array(count);
  const touchesBorder = new Uint8Array(count);
  for (let k = 0; k < runCount; k++) {
    const y = runs[4 * k];
    const piece = runs[4 * k + 3];
    areas[piece] += runs[4 * k + 2] - runs[4 * k + 1];
    if (y === 0 || y === height - 1 || runs[4 * k + 1] === 0 || runs[4 * k + 2] === width) touchesBorder[piece] = 1;
  }
  return { count, runCount, runs: runs.subarray(0, 4 * runCount), areas, touchesBorder };
}
