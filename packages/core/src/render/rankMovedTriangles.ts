/** A triangle with a corner farther than this (image px, |dx| + |dy|) from its reference place has moved. */
export const MOVED_DISTANCE = 0.5;

/**
 * How far each triangle of a posed mesh moved, for drawing order: its corner farthest from its reference place,
 * |dx| + |dy| in image pixels, or 0 when no corner moved more than {@link MOVED_DISTANCE} (hundredths of a pixel of
 * solver drift on a still body count as still).
 *
 * Why a rank and not a still/moved flag: a skinned or ARAP-solved pose nudges the body near a joint by a pixel or
 * two, and drawn first-wins in mesh order those triangles covered a limb turned across them (char1's forearm turned
 * 90° into the belly vanished). Drawn most-moved first, the limb goes over what barely moved.
 * @param reference Positions that count as not moved `[x0, y0, ...]`, image pixels (the rest mesh, or the rest
 *   mesh under the figure's own transform).
 * @param posed Posed positions, same layout.
 * @param triangles 3 vertex ids per triangle.
 * @returns Per triangle, its displacement in pixels (0: still).
 * @example const moved = rankMovedTriangles(mesh.vertices, posed, mesh.triangles)
 */
export function rankMovedTriangles(reference: Float64Array, posed: Float64Array, triangles: Uint32Array): Float64Array {
  const moved = new Float64Array(triangles.length / 3);
  for (let t = 0; t < moved.length; t++) {
    let most = 0;
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * t + k];
      const d = Math.abs(posed[2 * v] - reference[2 * v]) + Math.abs(posed[2 * v + 1] - reference[2 * v + 1]);
      if (d > most) most = d;
    }
    moved[t] = most > MOVED_DISTANCE ? most : 0;
  }
  return moved;
}

/**
 * The triangles of a skirted mesh (see `skirtMesh`) in first-wins drawing order for one layer: the mesh's own
 * triangles before every skirt triangle (so overlaps never blend twice), each group by descending displacement of
 * its owner (the most moved wins), ties in mesh order.
 * @param triangles The skirted mesh's triangles, 3 vertex ids each: the mesh's own first, then the skirts.
 * @param owners Per skirted triangle, the mesh triangle it belongs to.
 * @param meshTriangles How many of `triangles` are the mesh's own.
 * @param include Per mesh triangle, whether this layer draws it.
 * @param displacement Per mesh triangle, from {@link rankMovedTriangles}.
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
