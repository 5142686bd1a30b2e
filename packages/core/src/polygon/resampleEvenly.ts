/** An evenly resampled outline, each point tagged with where it lies along its source outline. */
export interface ResampledOutline {
  /** `[x0, y0, ...]`, image pixels. */
  readonly points: Float64Array;
  /**
   * Per point, its position along the source outline in point-index units: `i + t` lies on the chord
   * that replaced source points `i .. j` (t in [0, 1) scaled over that span); integers are source points.
   * Ascending, in [0, source point count).
   */
  readonly positions: Float64Array;
}

/**
 * Resamples the closed polyline through `source[kept[0]], source[kept[1]], ...` so that its edges have
 * equal length as Teddy does: `count = max(3, round(perimeter / edgeLength))` points at equal arc
 * length, starting at the first kept point.
 * @param source `[x0, y0, ...]`, image pixels, the closed outline the kept points index into.
 * @param kept Ascending indices into `source` of the polyline's vertices (at least 2).
 * @param edgeLength Wanted edge length in pixels (> 0).
 * @returns The resampled points and their positions along `source`.
 * @example resampleEvenly(points, douglasPeuckerClosed(points, 0.75), 4)
 */
export function resampleEvenly(source: Float64Array, kept: Uint32Array, edgeLength: number): ResampledOutline {
  const n = source.length >> 1;
  const m = kept.length;
  const cum = new Float64Array(m + 1);
  for (let j = 0; j < m; j++) {
    const a = kept[j];
    const b = kept[(j + 1) % m];
    cum[j + 1] = cum[j] + Math.hypot(source[2 * b] - source[2 * a], source[2 * b + 1] - source[2 * a + 1]);
  }
  const perimeter = cum[m];
  const count = Math.max(3, Math.round(perimeter / edgeLength));
  const step = perimeter / count;
  const points = new Float64Array(2 * count);
  const positions = new Float64Array(count);
  let j = 0;
  for (let k = 0; k < count; k++) {
    const s = k * step;
    while (j < m - 1 && cum[j + 1] <= s) j++;
    const len = cum[j + 1] - cum[j];
    const t = len > 0 ? (s - cum[j]) / len : 0;
    const a = kept[j];
    const b = j + 1 < m ? kept[j + 1] : n;
    const bb = b % n;
    points[2 * k] = source[2 * a] + t * (source[2 * bb] - source[2 * a]);
    points[2 * k + 1] = source[2 * a + 1] + t * (source[2 * bb + 1] - source[2 * a + 1]);
    positions[k] = t === 0 ? a : Math.min(a + t * (b - a), b - 1e-9);
  }
  return { points, positions };
}
