import { orient2d } from 'robust-predicates';
import type { TriMesh } from '../types.ts';
import { buildSegmentGrid, nearContour } from './segmentGrid.ts';

/** Interior points of a refined mesh with the CDT triangle holding each. */
export interface InteriorPoints {
  /** `[x0, y0, ...]`, image pixels, in row-major order of the grid (top row first). */
  readonly points: Float64Array;
  /** Per point, the id of the CDT triangle that holds it. */
  readonly triangles: Int32Array;
}

/**
 * The points of a hexagonal grid (rows `spacing · √3 / 2` apart, odd rows shifted by half a spacing,
 * anchored at the image origin) that lie inside the CDT and at least `margin` from every contour edge.
 *
 * Each CDT triangle is scanned row by row over its own extent, so a point's triangle comes with it; a
 * point on an edge shared by two triangles is taken once (by the lower triangle id).
 * @param cdt The contour CDT (vertices = the polygon, image pixels; triangles counter-clockwise, `orient` > 0).
 * @param spacing Grid spacing in pixels (> 0).
 * @param margin Smallest distance to the contour in pixels.
 * @param starts The CDT's contour rings (`contourRings`); default one ring of all its vertices.
 * @returns The points and their CDT triangles.
 * @example interiorPoints(rig.mesh, 8, 4).points.length / 2
 */
export function interiorPoints(cdt: TriMesh, spacing: number, margin: number, starts?: Uint32Array): InteriorPoints {
  const { vertices, triangles } = cdt;
  const box = bounds(vertices);
  const dy = (spacing * Math.sqrt(3)) / 2;
  const r0 = Math.ceil(box.minY / dy);
  const rows = Math.floor(box.maxY / dy) - r0 + 1;
  const c0 = Math.floor(box.minX / spacing) - 1;
  const cols = Math.ceil(box.maxX / spacing) - c0 + 2;
  if (rows <= 0 || cols <= 0) return { points: new Float64Array(0), triangles: new Int32Array(0) };
  const owner = new Int32Array(rows * cols).fill(-1);
  const grid = buildSegmentGrid(vertices, Math.max(margin, 1e-9), starts);
  for (let t = 0; t < triangles.length / 3; t++) scanTriangle(vertices, triangles, t, spacing, dy, r0, c0, cols, rows, owner);
  let count = 0;
  for (let key = 0; key < owner.length; key++) {
    if (owner[key] < 0) continue;
    const { x, y } = gridPoint(key, cols, r0, c0, spacing, dy);
    if (nearContour(grid, x, y, margin)) owner[key] = -1;
    else count++;
  }
  const points = new Float64Array(2 * count);
  const out = new Int32Array(count);
  for (let key = 0, i = 0; key < owner.length; key++) {
    if (owner[key] < 0) continue;
    const { x, y } = gridPoint(key, cols, r0, c0, spacing, dy);
    points[2 * i] = x;
    points[2 * i + 1] = y;
    out[i++] = owner[key];
  }
  return { points, triangles: out };
}

function bounds(vertices: Float64Array): { minX: number; minY: number; maxX: number; maxY: number } {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < vertices.length; i += 2) {
    minX = Math.min(minX, vertices[i]);
    maxX = Math.max(maxX, vertices[i]);
    minY = Math.min(minY, vertices[i + 1]);
    maxY = Math.max(maxY, vertices[i + 1]);
  }
  return { minX, minY, maxX, maxY };
}

function gridPoint(key: number, cols: number, r0: number, c0: number, spacing: number, dy: number): { x: number; y: number } {
  const r = r0 + Math.floor(key / cols);
  const c = c0 + (key % cols);
  return { x: (c + (r & 1 ? 0.5 : 0)) * spacing, y: r * dy };
}

/** Marks in `owner` the grid points inside triangle t (first triangle wins on shared edges). */
function scanTriangle(
  vertices: Float64Array,
  triangles: Uint32Array,
  t: number,
  spacing: number,
  dy: number,
  r0: number,
  c0: number,
  cols: number,
  rows: number,
  owner: Int32Array,
): void {
  const a = 2 * triangles[3 * t];
  const b = 2 * triangles[3 * t + 1];
  const c = 2 * triangles[3 * t + 2];
  const xs = [vertices[a], vertices[b], vertices[c]];
  const ys = [vertices[a + 1], vertices[b + 1], vertices[c + 1]];
  const rowFirst = Math.max(0, Math.ceil(Math.min(ys[0], ys[1], ys[2]) / dy) - r0);
  const rowLast = Math.min(rows - 1, Math.floor(Math.max(ys[0], ys[1], ys[2]) / dy) - r0);
  for (let row = rowFirst; row <= rowLast; row++) {
    const r = r0 + row;
    const y = r * dy;
    const shift = r & 1 ? 0.5 : 0;
    let lo = Infinity;
    let hi = -Infinity;
    for (let k = 0; k < 3; k++) {
      const j = (k + 1) % 3;
      if ((ys[k] - y) * (ys[j] - y) > 0) continue;
      const x = ys[k] === ys[j] ? xs[k] : xs[k] + ((y - ys[k]) / (ys[j] - ys[k])) * (xs[j] - xs[k]);
      const x2 = ys[k] === ys[j] ? xs[j] : x;
      lo = Math.min(lo, x, x2);
      hi = Math.max(hi, x, x2);
    }
    // The interval is widened by a hair and every candidate is then tested exactly.
    for (let col = Math.ceil(lo / spacing - shift - 1e-9); col <= Math.floor(hi / spacing - shift + 1e-9); col++) {
      const key = row * cols + (col - c0);
      if (col - c0 < 0 || col - c0 >= cols || owner[key] >= 0) continue;
      const x = (col + shift) * spacing;
      if (orient2d(xs[0], ys[0], xs[1], ys[1], x, y) < 0) continue;
      if (orient2d(xs[1], ys[1], xs[2], ys[2], x, y) < 0) continue;
      if (orient2d(xs[2], ys[2], xs[0], ys[0], x, y) < 0) continue;
      owner[key] = t;
    }
  }
}
