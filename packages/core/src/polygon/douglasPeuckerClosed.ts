/**
 * Douglas–Peucker simplification of a closed outline: the kept points are input points, and every
 * dropped point lies within `tolerance` of the segment that replaces it.
 * Point 0 and the point farthest from it are always kept (they split the loop into two open chains).
 * @param points `[x0, y0, ...]`, image pixels, closed, no repeated closing point.
 * @param tolerance Largest distance in pixels of a dropped point from its replacing segment (≥ 0).
 * @param strength Optional, `n` values (one per point), filled with the squared tolerance below which each point
 *   is kept: the least squared distance of the splits that led to it (its own included), Infinity for the two
 *   points always kept, 0 for a dropped point. A larger tolerance splits the same spans at the same points, only
 *   fewer of them, so `douglasPeuckerAt(strength, t)` is this function's result for any `t ≥ tolerance`.
 * @returns Indices of the kept points, ascending, starting with 0.
 * @example douglasPeuckerClosed(points, 0.75)
 */
export function douglasPeuckerClosed(points: Float64Array, tolerance: number, strength?: Float64Array): Uint32Array {
  const n = points.length >> 1;
  if (strength) strength.fill(0, 0, n);
  if (n <= 3) {
    if (strength) strength.fill(Infinity, 0, n);
    return Uint32Array.from({ length: n }, (_, i) => i);
  }
  let far = 0;
  let farD = -1;
  for (let i = 1; i < n; i++) {
    const d = (points[2 * i] - points[0]) ** 2 + (points[2 * i + 1] - points[1]) ** 2;
    if (d > farD) {
      farD = d;
      far = i;
    }
  }
  const keep = new Uint8Array(n + 1);
  keep[0] = 1;
  keep[far] = 1;
  keep[n] = 1;
  const tol2 = tolerance * tolerance;
  const stack = new Int32Array(2 * n + 4);
  // Per span on the stack, the least split distance on its way from the top (Infinity for the two first spans).
  const spanStrength = strength ? new Float64Array(n + 2) : null;
  if (strength) {
    strength[0] = Infinity;
    strength[far] = Infinity;
    spanStrength![0] = Infinity;
    spanStrength![1] = Infinity;
  }
  let top = 0;
  stack[top++] = 0;
  stack[top++] = far;
  stack[top++] = far;
  stack[top++] = n;
  while (top > 0) {
    const b = stack[--top];
    const a = stack[--top];
    if (b - a < 2) continue;
    const ax = points[2 * a];
    const ay = points[2 * a + 1];
    const bx = points[2 * (b % n)];
    const by = points[2 * (b % n) + 1];
    let best = -1;
    let bestD = tol2;
    for (let i = a + 1; i < b; i++) {
      const d = segmentDistance2(points[2 * i], points[2 * i + 1], ax, ay, bx, by);
      if (d > bestD) {
        bestD = d;
        best = i;
      }
    }
    if (best < 0) continue;
    keep[best] = 1;
    if (spanStrength) {
      const through = Math.min(spanStrength[top >> 1], bestD);
      strength![best] = through;
      spanStrength[top >> 1] = through;
      spanStrength[(top >> 1) + 1] = through;
    }
    stack[top++] = a;
    stack[top++] = best;
    stack[top++] = best;
    stack[top++] = b;
  }
  let m = 0;
  for (let i = 0; i < n; i++) m += keep[i];
  const out = new Uint32Array(m);
  for (let i = 0, k = 0; i < n; i++) if (keep[i] === 1) out[k++] = i;
  return out;
}

/**
 * Douglas–Peucker's kept points at `tolerance`, from the strengths a run of `douglasPeuckerClosed` at a tolerance
 * no larger filled in (see there): the same indices as running it again at `tolerance`, without the distances.
 * @param strength Per point, as `douglasPeuckerClosed` filled it.
 * @param tolerance Pixels, at least the tolerance of the run that filled `strength`.
 * @returns Indices of the kept points, ascending, starting with 0.
 * @example const s = new Float64Array(n); douglasPeuckerClosed(points, 0.75, s); douglasPeuckerAt(s, 3)
 */
export function douglasPeuckerAt(strength: Float64Array, tolerance: number): Uint32Array {
  const tol2 = tolerance * tolerance;
  let m = 0;
  for (let i = 0; i < strength.length; i++) if (strength[i] > tol2) m++;
  const out = new Uint32Array(m);
  for (let i = 0, k = 0; i < strength.length; i++) if (strength[i] > tol2) out[k++] = i;
  return out;
}

/**
 * Squared distance from (px, py) to the segment from (ax, ay) to (bx, by). Computed from differences only, so that
 * a translated or quarter-turned outline gets bit-identical distances (and Douglas–Peucker the same choices).
 */
function segmentDistance2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const qx = px - ax;
  const qy = py - ay;
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? (qx * dx + qy * dy) / len2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const ex = t * dx - qx;
  const ey = t * dy - qy;
  return ex * ex + ey * ey;
}
