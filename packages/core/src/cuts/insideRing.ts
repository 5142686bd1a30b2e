/**
 * True when (x, y) lies inside a closed ring by the even–odd rule (points on the outline may go either way).
 * @param ring `[x0, y0, ...]`, image pixels, closed implicitly.
 * @example insideRing(Float64Array.of(0, 0, 10, 0, 10, 10, 0, 10), 5, 5) // true
 */
export function insideRing(ring: Float64Array, x: number, y: number): boolean {
  const n = ring.length >> 1;
  let inside = false;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const yi = ring[2 * i + 1];
    const yj = ring[2 * j + 1];
    if (yi > y !== yj > y && x < ((ring[2 * j] - ring[2 * i]) * (y - yi)) / (yj - yi) + ring[2 * i]) inside = !inside;
  }
  return inside;
}
