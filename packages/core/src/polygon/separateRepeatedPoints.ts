/**
 * Opens the zero-width parts of a traced outline so that it becomes a simple polygon: every point that
 * occurs more than once (a 1-pixel neck or spur passed twice) has each occurrence moved a little, by
 * a fifth of its shorter incident edge, along the bisector of its two edges towards the right of
 * travel in the (x, y) algebra — the background side of a Moore-traced outline (`traceContour` keeps
 * the shape on the left of travel, for outer contours and holes alike). The two passes of a neck end
 * up on opposite sides of the original line, a thin sliver apart, so neither crosses the other.
 * Points that occur once are copied unchanged.
 * @param points `[x0, y0, ...]`, image pixels, a closed outline without a repeated closing point.
 * @returns A new array of the same length.
 * @example separateRepeatedPoints(traceContours(mask).outer.points)
 */
export function separateRepeatedPoints(points: Float64Array): Float64Array {
  const out = new Float64Array(points);
  const n = points.length >> 1;
  if (n < 3) return out;
  const first = firstOccurrence(points);
  const repeated = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    if (first[i] !== i) {
      repeated[i] = 1;
      repeated[first[i]] = 1;
    }
  }
  for (let i = 0; i < n; i++) {
    if (repeated[i] === 0) continue;
    const p = (i + n - 1) % n;
    const q = (i + 1) % n;
    const x = points[2 * i];
    const y = points[2 * i + 1];
    let ix = x - points[2 * p];
    let iy = y - points[2 * p + 1];
    let ox = points[2 * q] - x;
    let oy = points[2 * q + 1] - y;
    const li = Math.hypot(ix, iy);
    const lo = Math.hypot(ox, oy);
    if (li === 0 || lo === 0) continue;
    ix /= li;
    iy /= li;
    ox /= lo;
    oy /= lo;
    // Right-hand normals of both edges, summed: the bisector on the background side.
    let bx = iy + oy;
    let by = -ix - ox;
    let bl = Math.hypot(bx, by);
    if (bl < 1e-9) {
      // The outline turns back on itself here: the free side is straight ahead.
      bx = ix;
      by = iy;
      bl = 1;
    }
    const delta = 0.2 * Math.min(li, lo);
    out[2 * i] = x + (delta * bx) / bl;
    out[2 * i + 1] = y + (delta * by) / bl;
  }
  return out;
}

/** For each point, the index of the first point with exactly the same coordinates (an open-addressing hash). */
function firstOccurrence(points: Float64Array): Int32Array {
  const n = points.length >> 1;
  let size = 16;
  while (size < 2 * n) size <<= 1;
  const table = new Int32Array(size).fill(-1);
  const first = new Int32Array(n);
  const mask = size - 1;
  for (let i = 0; i < n; i++) {
    const x = points[2 * i];
    const y = points[2 * i + 1];
    let slot = (Math.imul(Math.floor(x * 4) | 0, 0x9e3779b1) ^ Math.imul(Math.floor(y * 4) | 0, 0x85ebca77)) & mask;
    for (;;) {
      const j = table[slot];
      if (j < 0) {
        table[slot] = i;
        first[i] = i;
        break;
      }
      if (points[2 * j] === x && points[2 * j + 1] === y) {
        first[i] = j;
        break;
      }
      slot = (slot + 1) & mask;
    }
  }
  return first;
}
