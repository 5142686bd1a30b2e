import type { Contour, Mask } from '../types.ts';
import { HoneError } from '../errors.ts';

/**
 * Neighbour ring of Moore tracing, counter-clockwise as seen on screen (y down), starting from the top:
 * 0 top, 1 top-left, 2 left, 3 bottom-left, 4 bottom, 5 bottom-right, 6 right, 7 top-right.
 */
const DX = [0, -1, -1, -1, 0, 1, 1, 1];
const DY = [-1, -1, 0, 1, 1, 1, 0, -1];
/** Ring index of the offset (dx, dy), looked up at `(dy + 1) * 3 + (dx + 1)`; -1 for (0, 0). */
const RING_OF = [1, 0, 7, 2, -1, 6, 3, 4, 5];

/**
 * Traces one boundary of a foreground piece of `mask` by Moore-neighbour tracing, on pixel centres
 * (pixel (c, r) becomes the point (c, r)), the paper's way.
 *
 * At each boundary pixel its 8 neighbours are scanned counter-clockwise as seen on screen, starting
 * just after the *backtrack* (the background neighbour the tracer came from); the first foreground pixel
 * met right after a background pixel is the next boundary pixel, and the background pixel scanned just
 * before it becomes the next backtrack. Outside the picture counts as background, so shapes touching
 * the border trace like any other.
 *
 * Start pixel and entry direction: the caller gives the start pixel and `entry`, the ring index of a
 * background 4-neighbour of it to enter from (0 top, 2 left, 4 bottom, 6 right). For an outer contour
 * use the piece's first pixel in raster order with `entry = 0` (its top neighbour is background: this
 * is the paper's "starting from the top"); for a hole use the piece pixel just above the hole's first
 * pixel in raster order with `entry = 4` (the hole pixel below it).
 *
 * Stopping: Jacob's criterion: tracing stops when the start pixel is entered again the same way, tested
 * as "at the start pixel, the next step repeats the very first step (same pixel, same backtrack)". The
 * tracer passes a 1-pixel neck twice, once from each side, and does not stop there.
 *
 * Orientation: the points are returned in the reverse of the visiting order so that the piece lies to
 * the left of travel in the (x, y) algebra: an outer contour has a positive `signedArea` (clockwise as
 * seen on screen), a hole contour a negative one. A lone pixel gives a 1-point contour.
 * @param mask The binary mask (1 = foreground).
 * @param startX Start pixel column; it must be foreground.
 * @param startY Start pixel row.
 * @param entry Ring index (0, 2, 4 or 6) of a background (or outside) 4-neighbour of the start pixel. Default 0 (top).
 * @returns The contour, `[x0, y0, ...]` in image pixels, no repeated closing point.
 * @throws HoneError `BAD_ARGUMENT` when the start pixel is not foreground or the entry neighbour is not background.
 * @example traceContour(mask, 3, 0) // outer contour of the piece whose first raster pixel is (3, 0)
 */
export function traceContour(mask: Mask, startX: number, startY: number, entry = 0): Contour {
  const { width: w, height: h, data } = mask;
  const fg = (x: number, y: number): boolean => x >= 0 && y >= 0 && x < w && y < h && data[y * w + x] !== 0;
  if (!Number.isInteger(startX) || !Number.isInteger(startY) || !fg(startX, startY)) {
    throw new HoneError('BAD_ARGUMENT', `traceContour: start pixel (${startX}, ${startY}) is not foreground`);
  }
  if ((entry & 1) !== 0 || entry < 0 || entry > 7 || fg(startX + DX[entry], startY + DY[entry])) {
    throw new HoneError('BAD_ARGUMENT', `traceContour: entry ${entry} is not a background 4-neighbour of the start pixel`);
  }
  let buf = new Int32Array(256);
  let n = 0;
  buf[n++] = startX;
  buf[n++] = startY;
  let x = startX;
  let y = startY;
  let back = entry;
  let firstX = -1;
  let firstY = -1;
  let firstBack = -1;
  // Each step passes one (pixel, background run) pair; a pixel has at most 4 runs, so this bounds a correct trace.
  const maxSteps = 4 * w * h + 8;
  // Ring offsets in the row-major data, for pixels whose 8 neighbours all lie inside the picture.
  const offset = DX.map((dx, k) => DY[k] * w + dx);
  for (let step = 0; step < maxSteps; step++) {
    let found = -1;
    if (x > 0 && y > 0 && x < w - 1 && y < h - 1) {
      const at = y * w + x;
      for (let k = 1; k < 8; k++) {
        const dir = (back + k) & 7;
        if (data[at + offset[dir]] !== 0) {
          found = dir;
          break;
        }
      }
    } else {
      for (let k = 1; k < 8; k++) {
        const dir = (back + k) & 7;
        if (fg(x + DX[dir], y + DY[dir])) {
          found = dir;
          break;
        }
      }
    }
    if (found < 0) break; // a lone pixel
    const prev = (found + 7) & 7;
    const nx = x + DX[found];
    const ny = y + DY[found];
    // The backtrack is 4-adjacent to the new pixel (consecutive ring pixels are 4-neighbours).
    const nb = RING_OF[(y + DY[prev] - ny + 1) * 3 + (x + DX[prev] - nx + 1)];
    if (step === 0) {
      firstX = nx;
      firstY = ny;
      firstBack = nb;
    } else if (x === startX && y === startY && nx === firstX && ny === firstY && nb === firstBack) {
      n -= 2; // the start pixel was appended again on arrival
      return { points: reversed(buf, n) };
    }
    if (n + 2 > buf.length) {
      const grown = new Int32Array(buf.length * 2);
      grown.set(buf);
      buf = grown;
    }
    buf[n++] = nx;
    buf[n++] = ny;
    x = nx;
    y = ny;
    back = nb;
  }
  if (n === 2) return { points: new Float64Array([startX, startY]) };
  throw new Error('traceContour: tracing did not close (internal error)');
}

/** The first `n` values of `buf` as points in reverse order. */
function reversed(buf: Int32Array, n: number): Float64Array {
  const m = n >> 1;
  const out = new Float64Array(n);
  // Keep the start pixel first, then the rest backwards.
  out[0] = buf[0];
  out[1] = buf[1];
  for (let i = 1; i < m; i++) {
    out[2 * i] = buf[2 * (m - i)];
    out[2 * i + 1] = buf[2 * (m - i) + 1];
  }
  return out;
}
