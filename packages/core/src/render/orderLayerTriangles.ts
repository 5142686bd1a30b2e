/**
 * The triangles of a skirted mesh (see `skirtMesh`) in first-wins drawing order for one layer: the mesh's own
 * triangles before every skirt triangle (so overlaps never blend twice), each group by descending displacement of
 * its owner (the most moved wins), ties in mesh order.
 * @param triangles The skirted mesh's triangles, 3 vertex ids each: the mesh's own first, then the skirts.
 * @param owners Per skirted triangle, the mesh triangle it belongs to.
 * @param meshTriangles How many of `triangles` are the mesh's own.
 * @param include Per mesh triangle, whether this layer draws it.
 * @param displacement Per mesh triangle, from `rankMovedTriangles`.
 * @returns The chosen triangles' vertex ids, 3 each, in drawing order.
 */
export function orderLayerTriangles(triangles: Uint32Array, owners: Uint32Array, meshTriangles: number, include: (meshTriangle: number) => boolean, displacement: Float64Array): Uint32Array {
  const chosen: number[] = [];
  for (let t = 0; t < owners.length; t++) if (include(owners[t])) chosen.push(t);
  chosen.sort((a, b) => Number(a >= meshTriangles) - Number(b >= meshTriangles) || displacement[owners[b]] - displacement[owners[a]] || a - b);
  const out = new Uint32Array(3 * chosen.length);
  chosen.forEach((t, i) => out.set(triangles.subarray(3 * t, 3 * t + 3), 3 * i));
  return out;
}
