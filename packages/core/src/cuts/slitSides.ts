/**
 * The two sides of a slit `width` pixels wide along a polyline: each point pushed `width / 2` to its left and
 * to its right, along the bisector of its two segments' normals (the end points along their one segment's).
 *
 * "Left" is the side of +(−dy, dx) for a step (dx, dy) in image pixels (y down: on screen, the right hand
 * of the direction of travel). Where the polyline turns sharply the bisector is shortened, never mitred, so the
 * sides stay `width / 2` or less from it; callers check the ring they build for simplicity.
 * @param points The polyline `[x0, y0, ...]`, image pixels, ≥ 2 points, no two consecutive equal.
 * @param width The slit's width in pixels (> 0).
 * @returns `left` and `right`, each `[x0, y0, ...]` with one point per polyline point. Never throws.
 * @example slitSides(Float64Array.of(0, 0, 10, 0), 1).left // [0, 0.5, 10, 0.5]
 */
export function slitSides(points: Float64Array, width: number): { left: Float64Array; right: Float64Array } {
  const n = points.length >> 1;
  const left = new Float64Array(2 * n);
  const right = new Float64Array(2 * n);
  const half = width / 2;
  for (let i = 0; i < n; i++) {
    const [ax, ay] = normalOf(points, Math.max(0, i - 1), Math.max(1, i));
    const [bx, by] = normalOf(points, Math.min(n - 2, i), Math.min(n - 1, i + 1));
    let nx = ax + bx;
    let ny = ay + by;
    const length = Math.hypot(nx, ny);
    if (length < 1e-9) {
      nx = ax;
      ny = ay;
    } else {
      nx /= length;
      ny /= length;
    }
    left[2 * i] = points[2 * i] + half * nx;
    left[2 * i + 1] = points[2 * i + 1] + half * ny;
    right[2 * i] = points[2 * i] - half * nx;
    right[2 * i + 1] = points[2 * i + 1] - half * ny;
  }
  return { left, right };
}

/** Unit normal (−dy, dx) of the step from point i to point j. */
function normalOf(points: Float64Array, i: number, j: number): [number, number] {
  const dx = points[2 * j] - points[2 * i];
  const dy = points[2 * j + 1] - points[2 * i + 1];
  const length = Math.hypot(dx, dy) || 1;
  return [-dy / length, dx / length];
}
