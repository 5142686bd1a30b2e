/**
 * The triangle that holds the point (x, y), or when none does, the triangle nearest to it.
 *
 * Orientation-agnostic (either winding works). A point on an edge shared by two triangles gets the
 * lower triangle id. Linear in the number of triangles: used only where a joint's triangle is unknown.
 *
 * @param vertices `[x0, y0, x1, y1, ...]`, image pixels.
 * @param triangles 3 vertex ids per triangle.
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @returns A triangle id, or -1 when there are no triangles.
 * @example locateTriangle(mesh.vertices, mesh.triangles, 10, 20)
 */
export function locateTriangle(vertices: Float64Array, triangles: Uint32Array, x: number, y: number): number {
  let best = -1;
  let bestDistance = Infinity;
  for (let t = 0; t < triangles.length / 3; t++) {
    const distance = pointTriangleDistanceSquared(vertices, triangles, t, x, y);
    if (distance === 0) return t;
    if (distance < bestDistance) {
      bestDistance = distance;
      best = t;
    }
  }
  return best;
}

/** Squared distance from (x, y) to triangle t (0 inside or on its boundary). */
function pointTriangleDistanceSquared(vertices: Float64Array, triangles: Uint32Array, t: number, x: number, y: number): number {
  const a = triangles[3 * t];
  const b = triangles[3 * t + 1];
  const c = triangles[3 * t + 2];
  const ax = vertices[2 * a];
  const ay = vertices[2 * a + 1];
  const bx = vertices[2 * b];
  const by = vertices[2 * b + 1];
  const cx = vertices[2 * c];
  const cy = vertices[2 * c + 1];
  const d1 = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
  const d2 = (cx - bx) * (y - by) - (cy - by) * (x - bx);
  const d3 = (ax - cx) * (y - cy) - (ay - cy) * (x - cx);
  const hasNegative = d1 < 0 || d2 < 0 || d3 < 0;
  const hasPositive = d1 > 0 || d2 > 0 || d3 > 0;
  if (!(hasNegative && hasPositive)) return 0;
  return Math.min(
    segmentDistanceSquared(ax, ay, bx, by, x, y),
    segmentDistanceSquared(bx, by, cx, cy, x, y),
    segmentDistanceSquared(cx, cy, ax, ay, x, y),
  );
}

function segmentDistanceSquared(ax: number, ay: number, bx: number, by: number, x: number, y: number): number {
  const ex = bx - ax;
  const ey = by - ay;
  const lengthSquared = ex * ex + ey * ey;
  const s = lengthSquared > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / lengthSquared)) : 0;
  const dx = x - ax - s * ex;
  const dy = y - ay - s * ey;
  return dx * dx + dy * dy;
}
