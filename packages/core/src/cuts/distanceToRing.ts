import { segmentDistance } from './segmentDistance.ts';

/**
 * Distance in pixels from a point to the nearest edge of a closed ring (point–segment distance, every edge).
 * @param ring `[x0, y0, ...]`, image pixels, closed implicitly (last point joins the first).
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @returns The distance in pixels; Infinity for a ring of under 2 points. Never throws.
 * @example distanceToRing(Float64Array.of(0, 0, 10, 0, 10, 10, 0, 10), 5, 2) // 2
 */
export function distanceToRing(ring: Float64Array, x: number, y: number): number {
  const n = ring.length >> 1;
  let best = Infinity;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const d = segmentDistance(x, y, ring[2 * j], ring[2 * j + 1], ring[2 * i], ring[2 * i + 1]);
    if (d < best) best = d;
  }
  return best;
}
