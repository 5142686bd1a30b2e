/**
 * Spreads mark 1 over the triangles of a delaunator triangulation from every triangle already marked 1,
 * crossing only edges that are not walls; the shared flood of `triangulatePolygon` and `triangulateSteiner`.
 * @param halfedges Delaunator's half-edge twins (per half-edge `e`, its twin or -1 on the hull).
 * @param wall Per half-edge, 1 when the flood must not cross it (a constrained contour edge), else 0.
 * @param side Per triangle, 0 unmarked, 1 seed/reached, any other value a triangle the flood must not
 *   reach; updated in place (reached unmarked triangles become 1).
 * @returns False when the flood reached a triangle marked neither 0 nor 1 (the caller's "not simple"),
 *   true otherwise. Never throws.
 * @example const ok = floodTriangles(del.halfedges, wall, side);
 */
export function floodTriangles(halfedges: Int32Array, wall: Uint8Array, side: Uint8Array): boolean {
  const count = side.length;
  const stack = new Int32Array(count);
  let top = 0;
  for (let t = 0; t < count; t++) if (side[t] === 1) stack[top++] = t;
  while (top > 0) {
    const t = stack[--top];
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      const twin = halfedges[e];
      if (twin < 0 || wall[e]) continue;
      const u = (twin / 3) | 0;
      if (side[u] === 1) continue;
      if (side[u] !== 0) return false;
      side[u] = 1;
      stack[top++] = u;
    }
  }
  return true;
}
