import { distanceToRing } from './distanceToRing.ts';
import { insideRing } from './insideRing.ts';

/**
 * The stretches of a cut polyline that run inside a polygon, at least `clearance` pixels from its outline,
 * each resampled evenly: the parts of a user's stroke (or an inner line) that can become slits.
 *
 * The polyline is sampled every pixel; a sample is kept when it lies inside the polygon (even–odd rule) at
 * least `clearance` from every edge; each run of kept samples at least `minLength` long becomes one stretch,
 * resampled to points about `spacing` apart (both ends kept). A stroke that leaves the shape and comes back
 * so gives two stretches; a stroke wholly outside gives none.
 * @param cut The polyline `[x0, y0, x1, y1, ...]`, image pixels (origin top-left, y down), ≥ 2 points, finite.
 * @param polygon The outer polygon `[x0, y0, ...]`, image pixels, closed implicitly.
 * @param clearance Smallest distance in pixels kept from the outline (> 0).
 * @param spacing Target distance in pixels between the points of a stretch (> 0).
 * @param minLength Shortest stretch kept, in pixels.
 * @returns The stretches, each `[x0, y0, ...]` with ≥ 2 points, in the cut's order. Never throws.
 * @example clipCut(Float64Array.of(-5, 50, 60, 50), square, 2, 4, 8) // one stretch from (2, 50) to (60, 50)
 */
export function clipCut(cut: Float64Array, polygon: Float64Array, clearance: number, spacing: number, minLength: number): Float64Array[] {
  const samples = sampleEvery(cut, 1);
  const out: Float64Array[] = [];
  let run: number[] = [];
  const flush = () => {
    if (run.length >= 4 && lengthOf(run) >= minLength) out.push(resample(run, spacing));
    run = [];
  };
  for (let i = 0; i < samples.length; i += 2) {
    const x = samples[i];
    const y = samples[i + 1];
    if (insideRing(polygon, x, y) && distanceToRing(polygon, x, y) >= clearance) run.push(x, y);
    else flush();
  }
  flush();
  return out;
}

/** The polyline with extra points so that no step is longer than `step` pixels (its own points kept). */
function sampleEvery(points: Float64Array, step: number): number[] {
  const out: number[] = [points[0], points[1]];
  for (let i = 2; i + 1 < points.length; i += 2) {
    const x0 = points[i - 2];
    const y0 = points[i - 1];
    const dx = points[i] - x0;
    const dy = points[i + 1] - y0;
    const parts = Math.max(1, Math.ceil(Math.hypot(dx, dy) / step));
    for (let k = 1; k <= parts; k++) out.push(x0 + (dx * k) / parts, y0 + (dy * k) / parts);
  }
  return out;
}

function lengthOf(points: ArrayLike<number>): number {
  let sum = 0;
  for (let i = 2; i + 1 < points.length; i += 2) sum += Math.hypot(points[i] - points[i - 2], points[i + 1] - points[i - 1]);
  return sum;
}

/** Evenly spaced points along a polyline, about `spacing` apart, first and last kept. */
function resample(points: number[], spacing: number): Float64Array {
  const total = lengthOf(points);
  const count = Math.max(1, Math.round(total / spacing));
  const step = total / count;
  const out: number[] = [points[0], points[1]];
  let along = 0;
  let next = step;
  for (let i = 2; i + 1 < points.length && out.length < 2 * count; i += 2) {
    const dx = points[i] - points[i - 2];
    const dy = points[i + 1] - points[i - 1];
    const length = Math.hypot(dx, dy);
    while (length > 0 && next <= along + length + 1e-9 && out.length < 2 * count) {
      const s = (next - along) / length;
      out.push(points[i - 2] + s * dx, points[i - 1] + s * dy);
      next += step;
    }
    along += length;
  }
  out.push(points[points.length - 2], points[points.length - 1]);
  return Float64Array.from(out);
}
