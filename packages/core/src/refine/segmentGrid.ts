import { segmentParameter } from '../math/segmentParameter.ts';

/** A bucket grid over the edges of closed rings (a polygon and its holes), for "is this point near the contour?" queries. */
export interface SegmentGrid {
  /** The rings' points `[x0, y0, ...]`, image pixels; edge i joins point i to point `next[i]`. */
  readonly points: Float64Array;
  /** Per point, the next point of its ring (i + 1, or the ring's first point after its last). */
  readonly next: Int32Array;
  /** Cell size in pixels. */
  readonly cell: number;
  readonly minX: number;
  readonly minY: number;
  readonly cols: number;
  readonly rows: number;
  /** `cols * rows + 1` offsets into `edges`, row-major. */
  readonly starts: Int32Array;
  /** Edge ids per cell. */
  readonly edges: Int32Array;
}

/**
 * Buckets the edges of the rings made by the n = `points.length / 2` points into square cells.
 * @param points `[x0, y0, ...]`, image pixels.
 * @param cell Cell size in pixels (> 0); queries up to this radius look at 3 × 3 cells.
 * @param starts Ring starts as `contourRings` gives them (ring r = ids `starts[r] .. starts[r + 1] - 1`);
 *   default `[0, n]`, one polygon.
 * @returns The grid (compressed rows of edge ids per cell).
 * @example nearContour(buildSegmentGrid(polygon.points, 4), 10, 10, 4)
 */
export function buildSegmentGrid(points: Float64Array, cell: number, starts?: Uint32Array): SegmentGrid {
  const n = points.length >> 1;
  const next = ringSuccessors(n, starts ?? Uint32Array.of(0, n));
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < n; i++) {
    minX = Math.min(minX, points[2 * i]);
    maxX = Math.max(maxX, points[2 * i]);
    minY = Math.min(minY, points[2 * i + 1]);
    maxY = Math.max(maxY, points[2 * i + 1]);
  }
  const cols = Math.max(1, Math.floor((maxX - minX) / cell) + 1);
  const rows = Math.max(1, Math.floor((maxY - minY) / cell) + 1);
  const offsets = new Int32Array(cols * rows + 1);
  const visit = (i: number, add: (key: number) => void) => {
    const j = next[i];
    const x0 = Math.floor((Math.min(points[2 * i], points[2 * j]) - minX) / cell);
    const x1 = Math.floor((Math.max(points[2 * i], points[2 * j]) - minX) / cell);
    const y0 = Math.floor((Math.min(points[2 * i + 1], points[2 * j + 1]) - minY) / cell);
    const y1 = Math.floor((Math.max(points[2 * i + 1], points[2 * j + 1]) - minY) / cell);
    for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) add(y * cols + x);
  };
  for (let i = 0; i < n; i++) visit(i, (key) => offsets[key + 1]++);
  for (let k = 0; k < cols * rows; k++) offsets[k + 1] += offsets[k];
  const fill = offsets.slice(0, cols * rows);
  const edges = new Int32Array(offsets[cols * rows]);
  for (let i = 0; i < n; i++) visit(i, (key) => (edges[fill[key]++] = i));
  return { points, next, cell, minX, minY, cols, rows, starts: offsets, edges };
}

/** Per point, the next point of its ring. */
function ringSuccessors(n: number, starts: Uint32Array): Int32Array {
  const next = new Int32Array(n);
  for (let r = 0; r + 1 < starts.length; r++) {
    for (let i = starts[r]; i < starts[r + 1]; i++) next[i] = i + 1 === starts[r + 1] ? starts[r] : i + 1;
  }
  return next;
}

/**
 * True when (x, y) lies closer than `radius` (≤ the grid's cell size) to an edge of the grid's polygon.
 * @param grid From {@link buildSegmentGrid}.
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @param radius Distance in pixels.
 * @returns Whether some edge is nearer than `radius`.
 * @example nearContour(grid, 10, 10, 4)
 */
export function nearContour(grid: SegmentGrid, x: number, y: number, radius: number): boolean {
  const { points, next, cell, minX, minY, cols, rows, starts, edges } = grid;
  const cx = Math.floor((x - minX) / cell);
  const cy = Math.floor((y - minY) / cell);
  const limit = radius * radius;
  for (let gy = Math.max(0, cy - 1); gy <= Math.min(rows - 1, cy + 1); gy++) {
    for (let gx = Math.max(0, cx - 1); gx <= Math.min(cols - 1, cx + 1); gx++) {
      const key = gy * cols + gx;
      for (let k = starts[key]; k < starts[key + 1]; k++) {
        const i = edges[k];
        const j = next[i];
        if (segmentDistanceSquared(points, i, j, x, y) < limit) return true;
      }
    }
  }
  return false;
}

function segmentDistanceSquared(points: Float64Array, i: number, j: number, x: number, y: number): number {
  const ax = points[2 * i];
  const ay = points[2 * i + 1];
  const ex = points[2 * j] - ax;
  const ey = points[2 * j + 1] - ay;
  const s = segmentParameter(x, y, ax, ay, ex, ey);
  const dx = x - ax - s * ex;
  const dy = y - ay - s * ey;
  return dx * dx + dy * dy;
}
