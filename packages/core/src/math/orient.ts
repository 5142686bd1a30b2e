import { orient2d } from 'robust-predicates';

/**
 * Exact orientation of three points of a flat point list, in the convention of `TriMesh.triangles`.
 *
 * Positive when a → b → c turns counter-clockwise as seen on screen (image pixels, y down), which is
 * `robust-predicates`' `orient2d` sign and delaunator's triangle order; in raw y-down coordinates this
 * is `(b - a) × (c - a) < 0`. Zero when the three are collinear, negative otherwise.
 * @param points `[x0, y0, x1, y1, ...]`, image pixels.
 * @param a Vertex id (index of a point, not of a coordinate).
 * @param b Vertex id.
 * @param c Vertex id.
 * @returns A value whose sign is exact (its magnitude is twice the triangle's area, approximately).
 * @example orient(new Float64Array([0, 0, 0, 1, 1, 0]), 0, 1, 2) > 0 // down, then up-right: CCW on screen
 */
export function orient(points: ArrayLike<number>, a: number, b: number, c: number): number {
  return orient2d(points[2 * a], points[2 * a + 1], points[2 * b], points[2 * b + 1], points[2 * c], points[2 * c + 1]);
}
