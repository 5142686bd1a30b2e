/**
 * Horizontal runs of pixels, four Int32 per run: run `k` at `[4k .. 4k + 3]` is row `y`, first
 * column `x0`, end column `x1` (exclusive), and a slot for its piece id (filled by `labelRuns`).
 * Runs are sorted by row, then by column, and never touch within a row. Image pixels, origin top-left.
 */
export interface RunList {
  /** The runs; may be longer than `4 * runCount` (spare capacity). */
  readonly runs: Int32Array;
  /** Number of runs. */
  readonly runCount: number;
}

/**
 * Appends run `(y, x0, x1)` to `runs` holding `count` runs, growing the array when full.
 * @returns The array to use from now on (`runs` itself, or a larger copy).
 * @example runs = pushRun(runs, count++, y, x0, x1);
 */
export function pushRun(runs: Int32Array<ArrayBuffer>, count: number, y: number, x0: number, x1: number): Int32Array<ArrayBuffer> {
  let out = runs;
  if (4 * count + 4 > runs.length) {
    out = new Int32Array(Math.max(64, runs.length * 2));
    out.set(runs);
  }
  out[4 * count] = y;
  out[4 * count + 1] = x0;
  out[4 * count + 2] = x1;
  return out;
}
