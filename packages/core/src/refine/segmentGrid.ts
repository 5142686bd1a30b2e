/** A bucket grid over the edges of a closed polygon, for "is this point near the contour?" queries. */
export interface SegmentGrid {
  /** The polygon `[x0, y0, ...]`, image pixels; edge i joins point i to point i + 1 (mod n). */
  readonly points: Float64Array;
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
 * Buckets the edges of the polygon made by the first n = `points.length / 2` points into square cells.
 * @param points `[x0, y0, ...]`, image pixels.
 * @param cell Cell size in pixels (> 0); queries up to this radius look at 3 × 3 cells.
 * @returns The grid (compressed rows of edge ids per cell).
 * @example nearContour(buildSegmentGrid(polygon.points, 4), 10, 10, 4)
 */
export function buildSegmentGrid(points: Float64Array, cell: number): SegmentGrid {
  const n = points.length >> 1;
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
  const starts = new Int32Array(cols * rows + 1);
  const visit = (i: number, add: (key: number) => void) => {
    const j = i + 1 === n ? 0 : i + 1;
    const x0 = Math.floor((Math.min(points[2 * i], points[2 * j]) - minX) / cell);
    const x1 = Math.floor((Math.max(points[2 * i], points[2 * j]) - minX) / cell);
    const y0 = Math.floor((Math.min(points[2 * i + 1], points[2 * j + 1]) - minY) / cell);
    const y1 = Math.floor((Math.max(points[2 * i + 1], points[2 * j + 1]) - minY) / cell);
    for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) add(y * cols + x);
  };
  for (let i = 0; i < n; i++) visit(i, (key) => starts[key + 1]++);
  for (let k = 0; k < cols * rows; k++) starts[k + 1] += starts[k];
  const fill = starts.slice(0, cols * rows);
  const edges = new Int32Array(starts[cols * rows]);
  for (let i = 0; i < n; i++) visit(i, (key) => (edges[fill[key]++] = i));
  return { points, cell, minX, minY, cols, rows, starts, edges };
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
  const { points, cell, minX, minY, cols, rows, starts, edges } = grid;
  const n = points.length >> 1;
  const cx = Math.floor((x - minX) / cell);
  const cy = Math.floor((y - minY) / cell);
  const limit = radius * radius;
  for (let gy = Math.max(0, cy - 1); gy <= Math.min(rows - 1, cy + 1); gy++) {
    for (let gx = Math.max(0, cx - 1); gx <= Math.min(cols - 1, cx + 1); gx++) {
      const key = gy * cols + gx;
      for (let k = starts[key]; k < starts[key + 1]; k++) {
        const i = edges[k];
        const j = i + 1 === n ? 0 : i + 1;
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
  const lengthSquared = ex * ex + ey * ey;
  const s = lengthSquared > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / lengthSquared)) : 0;
  const dx = x - ax - s * ex;
  const dy = y - ay - s * ey;
  return dx * dx + dy * dy;
}
