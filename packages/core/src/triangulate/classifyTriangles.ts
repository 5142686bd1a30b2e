import type { ClassifiedMesh, TriMesh } from '../types.ts';
import { TriangleClass } from '../types.ts';

/**
 * Classes every triangle of a contour CDT as Teddy does, by its count of contour edges
 * (`neighbors` equal to -1): terminal (2, or 3 for a polygon that is a lone triangle), sleeve (1),
 * junction (0).
 * @param mesh A contour-only triangulation, e.g. from `triangulatePolygon`.
 * @returns The same mesh arrays (shared, not copied) plus `classes`, one `TriangleClass` per triangle.
 * @example classifyTriangles(triangulatePolygon(square)).classes // Uint8Array [0, 0]: two terminals
 */
export function classifyTriangles(mesh: TriMesh): ClassifiedMesh {
  const { neighbors } = mesh;
  const count = neighbors.length / 3;
  const classes = new Uint8Array(count);
  for (let t = 0; t < count; t++) {
    const onContour = (neighbors[3 * t] < 0 ? 1 : 0) + (neighbors[3 * t + 1] < 0 ? 1 : 0) + (neighbors[3 * t + 2] < 0 ? 1 : 0);
    classes[t] = onContour >= 2 ? TriangleClass.terminal : onContour === 1 ? TriangleClass.sleeve : TriangleClass.junction;
  }
  return { vertices: mesh.vertices, triangles: mesh.triangles, neighbors: mesh.neighbors, classes };
}
