/**
 * Where on a segment the point nearest (x, y) lies: the parameter s ∈ [0, 1] along the segment from (ax, ay)
 * with direction (ex, ey) (all image pixels), so the nearest point is (ax + s·ex, ay + s·ey).
 * @param x Point x.
 * @param y Point y.
 * @param ax Segment start x.
 * @param ay Segment start y.
 * @param ex Segment end x minus start x.
 * @param ey Segment end y minus start y.
 * @returns s, clamped to [0, 1]; 0 for a zero-length segment.
 * @example segmentParameter(1, 5, 0, 0, 4, 0) // 0.25
 */
export function segmentParameter(x: number, y: number, ax: number, ay: number, ex: number, ey: number): number {
  const lengthSquared = ex * ex + ey * ey;
  return lengthSquared > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / lengthSquared)) : 0;
}
