import { orient2d } from 'robust-predicates';
import { segmentsIntersect } from '../math/segmentsIntersect.ts';

/**
 * Brute-force check that a closed polygon is simple and safe for a constrained Delaunay triangulation;
 * returns the problems found, empty when it is.
 * Checked over every pair of edges (quadratic, independent of `simplifyContour`'s sweep): at least 3
 * points, finite coordinates, no repeated point, no zero-length edge, no two adjacent edges folding
 * back onto each other, no two non-adjacent edges meeting (crossing, touching or overlapping, decided
 * exactly with robust predicates), and no point closer than `tolerance` to a non-adjacent edge.
 * @param points `[x0, y0, ...]`, image pixels, no repeated closing point.
 * @param tolerance Distance in pixels below which a point counts as lying on an edge. Default 1e-6.
 * @returns Human-readable problems (at most about 20); `[]` for a simple polygon.
 * @example expect(checkSimplePolygon(simplifyContour(contour).points)).toEqual([]);
 */
export function checkSimplePolygon(points: Float64Array, tolerance = 1e-6): string[] {
  const n = points.length >> 1;
  const problems: string[] = [];
  const add = (msg: string): boolean => {
    problems.push(msg);
    return problems.length >= 20;
  };
  if (n < 3) return [`a polygon needs at least 3 points, this one has ${n}`];
  for (let i = 0; i < 2 * n; i++) if (!Number.isFinite(points[i])) return [`coordinate ${i} is ${points[i]}`];
  const x = (i: number): number => points[2 * (i % n)];
  const y = (i: number): number => points[2 * (i % n) + 1];
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) if (x(i) === x(j) && y(i) === y(j) && add(`points ${i} and ${j} coincide`)) return problems;
    const o = orient2d(x(i), y(i), x(i + 1), y(i + 1), x(i + 2), y(i + 2));
    const back = (x(i) - x(i + 1)) * (x(i + 2) - x(i + 1)) + (y(i) - y(i + 1)) * (y(i + 2) - y(i + 1));
    if (o === 0 && back > 0 && add(`edges ${i} and ${(i + 1) % n} fold back onto each other`)) return problems;
  }
  for (let e = 0; e < n; e++) {
    for (let f = e + 2; f < n; f++) {
      if (e === 0 && f === n - 1) continue;
      const hit = segmentsIntersect(x(e), y(e), x(e + 1), y(e + 1), x(f), y(f), x(f + 1), y(f + 1));
      if (hit && add(`edges ${e} and ${f} intersect`)) return problems;
    }
  }
  for (let v = 0; v < n; v++) {
    for (let e = 0; e < n; e++) {
      if (e === v || (e + 1) % n === v) continue;
      const d = distanceToSegment(x(v), y(v), x(e), y(e), x(e + 1), y(e + 1));
      if (d < tolerance && add(`point ${v} lies within ${tolerance} px of edge ${e}`)) return problems;
    }
  }
  return problems;
}

function distanceToSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return Math.hypot(ax + t * dx - px, ay + t * dy - py);
}
