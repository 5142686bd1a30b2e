import { orient2d } from 'robust-predicates';
import { segmentsIntersect } from '../math/segmentsIntersect.ts';

/**
 * Finds the edges of a closed polygon that keep it from being simple, by a sweep over the edges'
 * x-extents: two non-adjacent edges that meet (cross, touch, overlap, or pass within `tolerance` of
 * each other's end points), a zero-length edge, and two adjacent edges that fold back onto each other.
 * Edge `i` runs from point `i` to point `(i + 1) % n`.
 * @param points `[x0, y0, ...]`, image pixels, closed, no repeated closing point.
 * @param tolerance Distance in pixels below which a vertex counts as lying on another edge. Default 1e-6.
 * @returns Conflicting edge pairs `[e0, f0, e1, f1, ...]` (e === f for a single bad edge); empty when simple.
 * @example findEdgeConflicts(polygon).length === 0 // the polygon is simple
 */
export function findEdgeConflicts(points: Float64Array, tolerance = 1e-6): Int32Array {
  const n = points.length >> 1;
  const out: number[] = [];
  if (n < 3) return new Int32Array(0);
  const minX = new Float64Array(n);
  const maxX = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const x0 = points[2 * i];
    const x1 = points[2 * j];
    minX[i] = Math.min(x0, x1) - tolerance;
    maxX[i] = Math.max(x0, x1) + tolerance;
    if (x0 === x1 && points[2 * i + 1] === points[2 * j + 1]) out.push(i, i);
    else if (foldsBack(points, i, j, (j + 1) % n)) out.push(i, j);
  }
  const order = new Uint32Array(n);
  for (let i = 0; i < n; i++) order[i] = i;
  order.sort((a, b) => minX[a] - minX[b]);
  for (let a = 0; a < n; a++) {
    const e = order[a];
    for (let b = a + 1; b < n; b++) {
      const f = order[b];
      if (minX[f] > maxX[e]) break;
      if (f === (e + 1) % n || e === (f + 1) % n) continue;
      if (edgesConflict(points, e, f, n, tolerance)) out.push(e, f);
    }
  }
  return Int32Array.from(out);
}

/** True when the edges p→v and v→q overlap (the outline turns back by 180°). */
function foldsBack(points: Float64Array, p: number, v: number, q: number): boolean {
  const px = points[2 * p], py = points[2 * p + 1];
  const vx = points[2 * v], vy = points[2 * v + 1];
  const qx = points[2 * q], qy = points[2 * q + 1];
  if (orient2d(px, py, vx, vy, qx, qy) !== 0) return false;
  return (px - vx) * (qx - vx) + (py - vy) * (qy - vy) > 0;
}

function edgesConflict(points: Float64Array, e: number, f: number, n: number, tolerance: number): boolean {
  const e1 = (e + 1) % n;
  const f1 = (f + 1) % n;
  const ax = points[2 * e], ay = points[2 * e + 1], bx = points[2 * e1], by = points[2 * e1 + 1];
  const cx = points[2 * f], cy = points[2 * f + 1], dx = points[2 * f1], dy = points[2 * f1 + 1];
  if (Math.max(ay, by) + tolerance < Math.min(cy, dy) || Math.max(cy, dy) + tolerance < Math.min(ay, by)) return false;
  if (segmentsIntersect(ax, ay, bx, by, cx, cy, dx, dy)) return true;
  if (tolerance <= 0) return false;
  const t2 = tolerance * tolerance;
  return (
    distance2(ax, ay, cx, cy, dx, dy) < t2 || distance2(bx, by, cx, cy, dx, dy) < t2 ||
    distance2(cx, cy, ax, ay, bx, by) < t2 || distance2(dx, dy, ax, ay, bx, by) < t2
  );
}

function distance2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return (ax + t * dx - px) ** 2 + (ay + t * dy - py) ** 2;
}
