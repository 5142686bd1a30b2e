import { segmentParameter } from '../math/segmentParameter.ts';

/**
 * Distance in pixels from (x, y) to the segment from (ax, ay) to (bx, by).
 * @example segmentDistance(0, 1, -1, 0, 1, 0) // 1
 */
export function segmentDistance(x: number, y: number, ax: number, ay: number, bx: number, by: number): number {
  const ex = bx - ax;
  const ey = by - ay;
  const s = segmentParameter(x, y, ax, ay, ex, ey);
  return Math.hypot(x - ax - s * ex, y - ay - s * ey);
}
