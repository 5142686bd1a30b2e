import type { Contour, ContourSet, Mask } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { RunList } from '../mask/pushRun.ts';
import { labelRuns, type MaskRuns } from './labelRuns.ts';
import { traceContour } from './traceContour.ts';

/**
 * Traces the outer contour and the hole contours of the mask's main foreground piece by Moore-neighbour
 * tracing (see `traceContour`), on pixel centres.
 *
 * The main piece is the largest 8-connected foreground piece by pixel count (the first in raster order
 * on a tie). Its outer contour starts at its first pixel in raster order, entered from the top. Holes
 * are the 4-connected background regions that touch the piece but neither the picture's border nor
 * the piece's outside (4-connected background is the dual of 8-connected foreground: a region closed
 * only by a diagonal step of foreground is a hole, which keeps holes consistent with the outer
 * contour). Each hole is traced on the piece pixels around it, starting at the piece pixel above the
 * hole's first pixel in raster order, entered from below; holes are listed in that raster order.
 * Islands inside holes are other pieces and are ignored.
 *
 * Orientation: `outer` has a positive `signedArea` (clockwise as seen on screen, y down); every hole a
 * negative one. Outline points are pixel centres; a 1-pixel neck is passed twice (the point repeats),
 * and a lone pixel gives a 1-point outer contour (later steps reject it).
 *
 * Cost: one pass over the mask bytes plus work proportional to runs and contour length; given the
 * mask's foreground runs (`foreground`, as the mask step found them: `MaskResult.runs`), no pass over
 * the bytes, and the same contours.
 * @param mask The binary mask (1 = foreground), image pixels, origin top-left, y down.
 * @param foreground Optional: the mask's foreground runs, exactly its nonzero pixels (see `labelRuns`).
 * @returns `{ outer, holes }`, points `[x0, y0, ...]` in image pixels.
 * @throws HoneError `NO_FOREGROUND` when the mask has no foreground pixel.
 * @example const { outer, holes } = traceContours(mask);
 */
export function traceContours(mask: Mask, foreground?: RunList): ContourSet {
  const runs = labelRuns(mask, foreground);
  const piece = largestPiece(runs);
  if (piece < 0) throw new HoneError('NO_FOREGROUND', 'the mask has no foreground pixel to trace');
  const sx = runs.start[piece];
  const sy = runs.row[piece];
  const outer = traceContour(mask, sx, sy, 0);
  const holes: Contour[] = [];
  for (const run of holeStartRuns(runs, piece, mask.width, mask.height)) {
    holes.push(traceContour(mask, runs.start[run], runs.row[run] - 1, 4));
  }
  return { outer, holes };
}

/** Root run of the largest foreground piece (it is also the piece's first run), or -1. */
function largestPiece(runs: MaskRuns): number {
  const { count, start, end, value, root } = runs;
  const size = new Float64Array(count);
  let best = -1;
  for (let k = 0; k < count; k++) if (value[k] === 1) size[root[k]] += end[k] - start[k];
  for (let k = 0; k < count; k++) if (value[k] === 1 && root[k] === k && (best < 0 || size[k] > size[best])) best = k;
  return best;
}

/** For each hole of the piece rooted at `piece`, its first run in raster order. */
function holeStartRuns(runs: MaskRuns, piece: number, w: number, h: number): number[] {
  const { count, start, end, row, value, root, rowStart } = runs;
  // 1 = outside (touches the border, or is the piece's own outside), 2 = a hole of the piece.
  const mark = new Uint8Array(count);
  for (let k = 0; k < count; k++) {
    if (value[k] === 0 && (row[k] === 0 || row[k] === h - 1 || start[k] === 0 || end[k] === w)) mark[root[k]] = 1;
  }
  const sy = row[piece];
  if (sy > 0) {
    // The pixel above the piece's first pixel is background outside the piece (it may sit in another piece's hole).
    const sx = start[piece];
    for (let k = rowStart[sy - 1]; k < rowStart[sy]; k++) if (start[k] <= sx && sx < end[k]) mark[root[k]] = 1;
  }
  for (let k = 0; k < count; k++) {
    // A background run's left neighbour in its row is a foreground run (unless it starts the row).
    if (value[k] === 0 && start[k] > 0 && mark[root[k]] === 0 && root[k - 1] === piece) mark[root[k]] = 2;
  }
  const starts: number[] = [];
  for (let k = 0; k < count; k++) {
    if (value[k] === 0 && mark[root[k]] === 2 && root[k] === k) starts.push(k);
  }
  return starts;
}
