import type { Mask } from '../types.ts';
import { pointsBounds } from '../math/pointsBounds.ts';

/** A stroke rasterized onto a grid: the mask and how its pixel centres map back to stroke coordinates. */
export interface StrokeRaster {
  /** Filled mask: 1 = on the stroke or enclosed by it (inside any of its loops). */
  readonly mask: Mask;
  /** Stroke x of grid column 0's centre. */
  readonly originX: number;
  /** Stroke y of grid row 0's centre. */
  readonly originY: number;
  /** Size of one grid cell in stroke pixels. */
  readonly cell: number;
}

/**
 * Rasterizes a closed stroke and fills every loop it makes: each segment marks every grid cell it
 * passes through (a 4-connected line, so nothing leaks through it), then everything the outside does
 * not reach by a 4-connected flood fill is inside. The filled piece's outer boundary is the outer
 * boundary of the union of the stroke's loops, to within a cell.
 * @param points `[x0, y0, ...]`, canvas pixels, closed (last point joins the first), finite.
 * @param cell Grid cell size in canvas pixels (> 0).
 * @returns The filled grid (with a one-cell empty border) and its mapping back to canvas pixels.
 * @example fillStrokeLoops(points, 0.5).mask
 */
export function fillStrokeLoops(points: Float64Array, cell: number): StrokeRaster {
  const n = points.length >> 1;
  const [minX, minY, maxX, maxY] = pointsBounds(points);
  const w = Math.floor((maxX - minX) / cell) + 3;
  const h = Math.floor((maxY - minY) / cell) + 3;
  const line = new Uint8Array(w * h);
  // Grid coordinates: a stroke point maps to (1 + (x - minX) / cell); cell (i, j) covers [i, i + 1) × [j, j + 1).
  const gx = (x: number): number => 1 + (x - minX) / cell;
  const gy = (y: number): number => 1 + (y - minY) / cell;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    markSegment(line, w, gx(points[2 * i]), gy(points[2 * i + 1]), gx(points[2 * j]), gy(points[2 * j + 1]));
  }
  const data = new Uint8Array(w * h).fill(1);
  const queue = new Int32Array(w * h);
  let tail = 0;
  // The one-cell border is empty, so a flood from the corner reaches the whole outside.
  data[0] = 0;
  queue[tail++] = 0;
  for (let head = 0; head < tail; head++) {
    const p = queue[head];
    const x = p % w;
    if (x > 0) tail = visit(p - 1, line, data, queue, tail);
    if (x < w - 1) tail = visit(p + 1, line, data, queue, tail);
    if (p >= w) tail = visit(p - w, line, data, queue, tail);
    if (p < w * (h - 1)) tail = visit(p + w, line, data, queue, tail);
  }
  return { mask: { width: w, height: h, data }, originX: minX - 0.5 * cell, originY: minY - 0.5 * cell, cell };
}

function visit(q: number, line: Uint8Array, data: Uint8Array, queue: Int32Array, tail: number): number {
  if (line[q] === 1 || data[q] === 0) return tail;
  data[q] = 0;
  queue[tail] = q;
  return tail + 1;
}

/** Marks every cell the segment passes through (Amanatides–Woo grid walk), giving a 4-connected line. */
function markSegment(line: Uint8Array, w: number, x0: number, y0: number, x1: number, y1: number): void {
  let cx = Math.floor(x0);
  let cy = Math.floor(y0);
  const ex = Math.floor(x1);
  const ey = Math.floor(y1);
  const dx = x1 - x0;
  const dy = y1 - y0;
  const sx = dx > 0 ? 1 : -1;
  const sy = dy > 0 ? 1 : -1;
  const tdx = dx !== 0 ? Math.abs(1 / dx) : Infinity;
  const tdy = dy !== 0 ? Math.abs(1 / dy) : Infinity;
  let tx = dx !== 0 ? (dx > 0 ? cx + 1 - x0 : x0 - cx) * tdx : Infinity;
  let ty = dy !== 0 ? (dy > 0 ? cy + 1 - y0 : y0 - cy) * tdy : Infinity;
  line[cy * w + cx] = 1;
  for (let guard = Math.abs(ex - cx) + Math.abs(ey - cy) + 2; guard > 0 && (cx !== ex || cy !== ey); guard--) {
    if (tx < ty) {
      cx += sx;
      tx += tdx;
    } else {
      cy += sy;
      ty += tdy;
    }
    line[cy * w + cx] = 1;
  }
}
