import type { TriMesh } from '../types.ts';

/** A circle: centre and radius, image pixels. */
export interface Circle {
  readonly x: number;
  readonly y: number;
  readonly r: number;
}

/**
 * The circumcircle of a triangle of a mesh: for a junction triangle of the contour CDT, Teddy's disc of the body
 * where limbs meet (the empty circle through its three outline points).
 * @param mesh The mesh (`vertices` image pixels, `triangles` 3 vertex ids each).
 * @param t The triangle id.
 * @returns Its circumcircle, or null for a degenerate (collinear) triangle.
 * @example circumcircle(rig.mesh, 12) // { x: 150.2, y: 104.9, r: 38.5 }
 */
export function circumcircle(mesh: TriMesh, t: number): Circle | null {
  const { vertices: v, triangles } = mesh;
  const ax = v[2 * triangles[3 * t]];
  const ay = v[2 * triangles[3 * t] + 1];
  const bx = v[2 * triangles[3 * t + 1]] - ax;
  const by = v[2 * triangles[3 * t + 1] + 1] - ay;
  const cx = v[2 * triangles[3 * t + 2]] - ax;
  const cy = v[2 * triangles[3 * t + 2] + 1] - ay;
  const d = 2 * (bx * cy - by * cx);
  if (d === 0) return null;
  const b2 = bx * bx + by * by;
  const c2 = cx * cx + cy * cy;
  const ux = (cy * b2 - by * c2) / d;
  const uy = (bx * c2 - cx * b2) / d;
  return { x: ax + ux, y: ay + uy, r: Math.hypot(ux, uy) };
}
