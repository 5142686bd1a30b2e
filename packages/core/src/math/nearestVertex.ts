/**
 * The point of a flat point list nearest (x, y) (ties: the lower id).
 * @param vertices `[x0, y0, x1, y1, ...]`, image pixels.
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @returns The vertex id, or -1 for an empty list.
 * @example nearestVertex(new Float64Array([0, 0, 10, 0]), 8, 1) // 1
 */
export function nearestVertex(vertices: Float64Array, x: number, y: number): number {
  let best = -1;
  let bestDistance = Infinity;
  for (let v = 0; v < vertices.length >> 1; v++) {
    const d = (vertices[2 * v] - x) ** 2 + (vertices[2 * v + 1] - y) ** 2;
    if (d < bestDistance) {
      bestDistance = d;
      best = v;
    }
  }
  return best;
}
