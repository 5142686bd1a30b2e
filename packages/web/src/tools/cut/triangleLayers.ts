import type { TriMesh } from '../../../../core/src/types.ts';

/**
 * Per triangle of the deformation mesh, its depth layer: that of the contour-CDT triangle it lies in (its vertices'
 * `cdtTriangle`, the most common of the three), so a cut part in layer 1 is painted over the body in layer 0 and one
 * sent back (layer −1) under it (`paintOrder`).
 * @param mesh The deformation mesh with `cdtTriangle` per vertex (without it, `layers` is read per triangle).
 * @param layers Per contour-CDT triangle, its layer; null: every triangle in layer 0.
 * @returns One layer per mesh triangle (a new array).
 */
export function triangleLayers(mesh: TriMesh & { readonly cdtTriangle?: Int32Array }, layers: Int32Array | null): Int32Array {
  const count = mesh.triangles.length / 3;
  const layerOf = new Int32Array(count);
  if (layers) for (let t = 0; t < count; t++) layerOf[t] = layerOfTriangle(mesh, layers, t);
  return layerOf;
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
