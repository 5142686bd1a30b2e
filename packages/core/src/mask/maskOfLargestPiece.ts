import { labelRuns } from './labelRuns.ts';
import type { RunList } from './pushRun.ts';
import type { KeptPiece } from './keepLargestPiece.ts';

/** The mask of the largest piece and its size. */
export interface LargestPiece extends KeptPiece {
  /** `width * height` bytes, row-major: 1 on the piece's pixels, else 0. */
  readonly mask: Uint8Array;
  /** The piece's bounding box `[x0, y0, x1, y1]`, image pixels, ends exclusive (`[0, 0, 0, 0]` when empty). */
  readonly box: readonly [number, number, number, number];
  /**
   * The piece's own runs, in order (see `RunList`; piece slots 0): exactly the pixels set in `mask`, so that
   * a later step (`traceContours`) can take them instead of scanning the mask again. Absent when a caller built
   * the mask otherwise.
   */
  readonly pieceRuns?: RunList;
}

/**
 * Paints the largest 8-connected piece of a set of runs into a new 0/1 mask; the other pieces are
 * left out. Writing only the kept runs spares a pass over the whole picture.
 * @param list Runs sorted by row then column (see `RunList`); their piece slots are overwritten.
 * @example maskOfLargestPiece(alphaRuns(sprite), sprite.width, sprite.height).mask
 */
export function maskOfLargestPiece(list: RunList, width: number, height: number): LargestPiece {
  const pieces = labelRuns(list, width, height, 8);
  const mask = new Uint8Array(width * height);
  if (pieces.count === 0) return { mask, area: 0, runs: 0, box: [0, 0, 0, 0], pieceRuns: { runs: new Int32Array(0), runCount: 0 } };
  let best = 0;
  for (let i = 1; i < pieces.count; i++) if (pieces.areas[i] > pieces.areas[best]) best = i;
  const { runs } = pieces;
  let kept = 0;
  for (let k = 0; k < pieces.runCount; k++) if (runs[4 * k + 3] === best) kept++;
  const own = new Int32Array(4 * kept);
  let x0 = width;
  let y0 = height;
  let x1 = 0;
  let y1 = 0;
  for (let k = 0, n = 0; k < pieces.runCount; k++) {
    if (runs[4 * k + 3] !== best) continue;
    const y = runs[4 * k];
    const a = runs[4 * k + 1];
    const b = runs[4 * k + 2];
    mask.fill(1, y * width + a, y * width + b);
    own[n++] = y;
    own[n++] = a;
    own[n++] = b;
    n++;
    if (a < x0) x0 = a;
    if (b > x1) x1 = b;
    if (y < y0) y0 = y;
    if (y + 1 > y1) y1 = y + 1;
  }
  return { mask, area: pieces.areas[best], runs: kept, box: [x0, y0, x1, y1], pieceRuns: { runs: own, runCount: kept } };
}
