import type { TriMesh } from '../types.ts';
import { locateTriangle } from '../pick/locateTriangle.ts';

/**
 * The triangle of `mesh` that holds (x, y) (on an edge: the lower id), or -1 when the point lies outside every
 * triangle: a joint may only be put where the character is.
 * @param mesh The contour CDT (vertices in image pixels).
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @returns A triangle id, or -1.
 * @example triangleHolding(rig.mesh, 120, 80)
 */
export function triangleHolding(mesh: TriMesh, x: number, y: number): number {
  const t = locateTriangle(mesh.vertices, mesh.triangles, x, y);
  if (t < 0) return -1;
  const { vertices: v, triangles } = mesh;
  let positive = false;
  let negative = false;
  for (let k = 0; k < 3; k++) {
    const a = 2 * triangles[3 * t + k];
    const b = 2 * triangles[3 * t + ((k + 1) % 3)];
    const cross = (v[b] - v[a]) * (y - v[a + 1]) - (v[b + 1] - v[a + 1]) * (x - v[a]);
    if (cross > 0) positive = true;
    if (cross < 0) negative = true;
  }
  // locateTriangle falls back to the nearest triangle; only one that really holds the point counts.
  return positive && negative ? -1 : t;
}
