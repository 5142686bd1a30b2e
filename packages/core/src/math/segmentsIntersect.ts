import { orient2d } from 'robust-predicates';

/**
 * True when the closed segments AB and CD share at least one point (a proper crossing, a touch at an
 * end point, or a collinear overlap), decided exactly with robust orientation predicates.
 * All coordinates are image pixels (origin top-left, y down).
 * @example segmentsIntersect(0, 0, 2, 2, 0, 2, 2, 0) // true
 */
export function segmentsIntersect(
  ax: number, ay: number, bx: number, by: number,
  cx: number, cy: number, dx: number, dy: number,
): boolean {
  const d1 = orient2d(ax, ay, bx, by, cx, cy);
  const d2 = orient2d(ax, ay, bx, by, dx, dy);
  if ((d1 > 0 && d2 > 0) || (d1 < 0 && d2 < 0)) return false;
  const d3 = orient2d(cx, cy, dx, dy, ax, ay);
  const d4 = orient2d(cx, cy, dx, dy, bx, by);
  if ((d3 > 0 && d4 > 0) || (d3 < 0 && d4 < 0)) return false;
  if (d1 !== 0 || d2 !== 0 || d3 !== 0 || d4 !== 0) return true;
  // All four collinear: they meet exactly when their extents overlap on both axes.
  return (
    Math.min(ax, bx) <= Math.max(cx, dx) && Math.min(cx, dx) <= Math.max(ax, bx) &&
    Math.min(ay, by) <= Math.max(cy, dy) && Math.min(cy, dy) <= Math.max(ay, by)
  );
}
