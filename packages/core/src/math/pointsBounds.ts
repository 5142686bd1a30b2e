/**
 * The bounding box of points `[x0, y0, x1, y1, ...]` (any coordinate space; image pixels here).
 * @param points Flat x, y pairs.
 * @returns `[minX, minY, maxX, maxY]`; `[Infinity, Infinity, -Infinity, -Infinity]` for no points. Never throws.
 * @example const [minX, minY, maxX, maxY] = pointsBounds(contour.points)
 */
export function pointsBounds(points: ArrayLike<number>): [number, number, number, number] {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i + 1 < points.length; i += 2) {
    minX = Math.min(minX, points[i]);
    maxX = Math.max(maxX, points[i]);
    minY = Math.min(minY, points[i + 1]);
    maxY = Math.max(maxY, points[i + 1]);
  }
  return [minX, minY, maxX, maxY];
}
