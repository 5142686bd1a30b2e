/**
 * Signed area of a closed polygon by the shoelace formula, on the coordinates exactly as given.
 *
 * `signedArea = ½ Σ (x_i · y_{i+1} − x_{i+1} · y_i)`, the closing edge (last → first) included.
 * In Hone's y-down image frame a positive value means the points run **clockwise as seen on screen**
 * (which is counter-clockwise in the usual y-up mathematical picture of the same numbers), i.e. the
 * inside lies to the left of the direction of travel in the (x, y) algebra. Hone's outer contours
 * have a positive signed area and holes a negative one.
 * @param points `[x0, y0, x1, y1, ...]`, image pixels (origin top-left, y down); no repeated closing point.
 * @returns The signed area in square pixels; 0 for fewer than 3 points.
 * @example signedArea(new Float64Array([0, 0, 1, 0, 1, 1])) // 0.5
 */
export function signedArea(points: Float64Array): number {
  const n = points.length >> 1;
  if (n < 3) return 0;
  // Shifting by the first point keeps the sum accurate far from the origin.
  const ox = points[0];
  const oy = points[1];
  let sum = 0;
  let px = points[2 * n - 2] - ox;
  let py = points[2 * n - 1] - oy;
  for (let i = 0; i < n; i++) {
    const x = points[2 * i] - ox;
    const y = points[2 * i + 1] - oy;
    sum += px * y - x * py;
    px = x;
    py = y;
  }
  return sum / 2;
}
