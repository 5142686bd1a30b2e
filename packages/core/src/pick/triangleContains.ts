/**
 * Whether triangle `t` holds the point (x, y), its edges included: the three edge cross products agree in
 * sign (either winding works).
 * @param vertices `[x0, y0, x1, y1, ...]`, image pixels.
 * @param triangles 3 vertex ids per triangle.
 * @param t The triangle id.
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @returns True inside or on the boundary. Never throws.
 * @example triangleContains(mesh.vertices, mesh.triangles, 4, 10, 20)
 */
export function triangleContains(vertices: Float64Array, triangles: Uint32Array, t: number, x: number, y: number): boolean {
  const v = vertices;
  const a = 2 * triangles[3 * t];
  const b = 2 * triangles[3 * t + 1];
  const c = 2 * triangles[3 * t + 2];
  const d1 = (v[b] - v[a]) * (y - v[a + 1]) - (v[b + 1] - v[a + 1]) * (x - v[a]);
  const d2 = (v[c] - v[b]) * (y - v[b + 1]) - (v[c + 1] - v[b + 1]) * (x - v[b]);
  const d3 = (v[a] - v[c]) * (y - v[c + 1]) - (v[a + 1] - v[c + 1]) * (x - v[c]);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}
