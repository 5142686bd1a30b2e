import type { ChordalAxis, TriMesh } from '../types.ts';

/** A mesh edge: edge `edge` (from `triangles[3 * triangle + edge]` to the next vertex) of `triangle`. */
export interface MeshEdge {
  readonly triangle: number;
  readonly edge: number;
}

/**
 * The mesh edge (of `triangle`) whose midpoint axis vertex `v` is (Teddy puts axis vertices at chord midpoints), or
 * null when `v` is no edge midpoint of its triangle (a junction centre, or a vertex without a triangle).
 *
 * A midpoint matches when it lies within 1e-6 of the edge's length from `v` (the axis computes it as (a + b) / 2).
 *
 * @param axis The chordal axis; `vertexTriangles[v]` names the triangle searched.
 * @param mesh The contour CDT the axis was built on.
 * @param v An axis vertex id.
 * @param triangle The triangle to search; default `axis.vertexTriangles[v]`.
 * @example chordOfVertex(axis, mesh, 7) // { triangle: 12, edge: 2 }
 */
export function chordOfVertex(axis: ChordalAxis, mesh: TriMesh, v: number, triangle = axis.vertexTriangles[v]): MeshEdge | null {
  const t = triangle;
  if (t < 0 || 3 * t + 2 >= mesh.triangles.length) return null;
  const x = axis.vertices[2 * v];
  const y = axis.vertices[2 * v + 1];
  const { vertices, triangles } = mesh;
  for (let k = 0; k < 3; k++) {
    const a = triangles[3 * t + k];
    const b = triangles[3 * t + ((k + 1) % 3)];
    const ax = vertices[2 * a];
    const ay = vertices[2 * a + 1];
    const bx = vertices[2 * b];
    const by = vertices[2 * b + 1];
    const dx = (ax + bx) / 2 - x;
    const dy = (ay + by) / 2 - y;
    const length2 = (bx - ax) ** 2 + (by - ay) ** 2;
    if (dx * dx + dy * dy <= 1e-12 * length2) return { triangle: t, edge: k };
  }
  return null;
}
