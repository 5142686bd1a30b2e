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
 * @param out Optional result of one number per triangle (no allocation when given; the editor ranks every frame).
 * @returns Per triangle, its displacement in pixels (0: still).
 * @example const moved = rankMovedTriangles(mesh.vertices, posed, mesh.triangles)
 */
export function rankMovedTriangles(reference: Float64Array, posed: Float64Array, triangles: Uint32Array, out?: Float64Array): Float64Array {
  const moved = out ?? new Float64Array(triangles.length / 3);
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
