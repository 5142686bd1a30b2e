import type { TriMesh } from '../types.ts';
import { locateTriangle } from '../pick/locateTriangle.ts';
import { triangleContains } from '../pick/triangleContains.ts';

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
  // locateTriangle falls back to the nearest triangle; only one that really holds the point counts.
  return t >= 0 && triangleContains(mesh.vertices, mesh.triangles, t, x, y) ? t : -1;
}
