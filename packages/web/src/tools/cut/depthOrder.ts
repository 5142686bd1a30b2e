import type { TriMesh } from '../../../../core/src/types.ts';

/**
 * The deformation mesh's triangles in drawing order by depth: ascending layer of the contour-CDT triangle each
 * lies in (its vertices' `cdtTriangle`, the most common of the three), stable within a layer, so a cut part in
 * layer 1 is drawn over the body in layer 0 and one sent back (layer −1) under it.
 * @param mesh The deformation mesh (3 vertex ids per triangle) with `cdtTriangle` per vertex.
 * @param layers Per contour-CDT triangle, its layer; null: the mesh's own order.
 * @returns The triangles reordered (a new array), or `mesh.triangles` itself when every layer is equal.
 */
export function depthOrder(mesh: TriMesh & { readonly cdtTriangle?: Int32Array }, layers: Int32Array | null): Uint32Array {
  const { triangles } = mesh;
  if (!layers || layers.every((l) => l === layers[0])) return triangles;
  const count = triangles.length / 3;
  const layerOf = new Int32Array(count);
  for (let t = 0; t < count; t++) layerOf[t] = layerOfTriangle(mesh, layers, t);
  const order = Array.from({ length: count }, (_, t) => t).sort((a, b) => layerOf[a] - layerOf[b] || a - b);
  const out = new Uint32Array(triangles.length);
  order.forEach((t, i) => out.set(triangles.subarray(3 * t, 3 * t + 3), 3 * i));
  return out;
}

/** The layer of deformation triangle t: that of the CDT triangle two of its vertices lie in, else the highest of the three (a seam triangle goes with the part in front). */
function layerOfTriangle(mesh: TriMesh & { readonly cdtTriangle?: Int32Array }, layers: Int32Array, t: number): number {
  const link = mesh.cdtTriangle;
  if (!link) return layers[t] ?? 0;
  const [a, b, c] = [0, 1, 2].map((k) => layers[link[mesh.triangles[3 * t + k]]] ?? 0);
  if (a === b || a === c) return a;
  if (b === c) return b;
  return Math.max(a, b, c);
}
