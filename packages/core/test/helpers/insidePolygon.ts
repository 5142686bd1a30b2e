// Test-only even-odd point-in-polygon test (a reference the tests check the mesh against).

/** True when (x, y) lies inside the closed polygon `points` = `[x0, y0, ...]` (even-odd rule). */
export function insidePolygon(points: Float64Array, x: number, y: number): boolean {
  let inside = false;
  const n = points.length >> 1;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const yi = points[2 * i + 1];
    const yj = points[2 * j + 1];
    if (yi > y !== yj > y && x < ((points[2 * j] - points[2 * i]) * (y - yi)) / (yj - yi) + points[2 * i]) inside = !inside;
  }
  return inside;
}
