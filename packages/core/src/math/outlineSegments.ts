import type { TriMesh } from '../types.ts';

/**
 * The outline of a mesh as segments, 4 numbers each (x0, y0, x1, y1, image pixels): its edges without a
 * neighbour (`neighbors` -1), outer contour and holes alike.
 * @param mesh A triangle mesh with adjacency (image pixels).
 * @returns `[x0, y0, x1, y1, ...]`, one segment per boundary edge.
 * @example outlineSegments(rig.mesh).length / 4 // the outline's edge count
 */
export function outlineSegments(mesh: TriMesh): Float64Array {
  const { vertices: v, triangles, neighbors } = mesh;
  const out: number[] = [];
  for (let k = 0; k < triangles.length; k++) {
    if (neighbors[k] !== -1) continue;
    const a = triangles[k];
    const b = triangles[k - (k % 3) + ((k + 1) % 3)];
    out.push(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1]);
  }
  return Float64Array.from(out);
}

/**
 * Distance from (x, y) to the nearest segment, negative when the point lies outside the region the segments bound
 * (even-odd crossing rule, so holes count as outside).
 * @param segments From `outlineSegments` (image pixels).
 * @param x Point, image pixels.
 * @param y Point, image pixels.
 * @returns Signed distance, pixels.
 * @example signedClearance(outlineSegments(rig.mesh), 120, 80) // 14.2 inside, -3 outside
 */
export function signedClearance(segments: Float64Array, x: number, y: number): number {
  let nearest = Infinity;
  let inside = false;
  for (let i = 0; i < segments.length; i += 4) {
    const ax = segments[i];
    const ay = segments[i + 1];
    const dx = segments[i + 2] - ax;
    const dy = segments[i + 3] - ay;
    const length2 = dx * dx + dy * dy;
    const u = length2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / length2)) : 0;
    const ex = ax + u * dx - x;
    const ey = ay + u * dy - y;
    nearest = Math.min(nearest, Math.sqrt(ex * ex + ey * ey));
    if (ay > y !== ay + dy > y && x < ax + (dx * (y - ay)) / dy) inside = !inside;
  }
  return inside ? nearest : -nearest;
}

/**
 * How much of the segment from (ax, ay) to (bx, by) lies outside the region the outline bounds, in pixels: the
 * lengths between its crossings with the outline whose midpoints are outside, summed.
 * @param segments From `outlineSegments` (image pixels).
 * @returns Length outside, pixels (0 for a segment wholly inside).
 * @example lengthOutside(outlineSegments(rig.mesh), 10, 10, 200, 40)
 */
export function lengthOutside(segments: Float64Array, ax: number, ay: number, bx: number, by: number): number {
  const ux = bx - ax;
  const uy = by - ay;
  const crossings = [0, 1];
  for (let i = 0; i < segments.length; i += 4) {
    const cx = segments[i];
    const cy = segments[i + 1];
    const vx = segments[i + 2] - cx;
    const vy = segments[i + 3] - cy;
    const denominator = ux * vy - uy * vx;
    if (denominator === 0) continue;
    const t = ((cx - ax) * vy - (cy - ay) * vx) / denominator;
    const s = ((cx - ax) * uy - (cy - ay) * ux) / denominator;
    if (t > 0 && t < 1 && s >= 0 && s <= 1) crossings.push(t);
  }
  if (crossings.length === 2) return signedClearance(segments, ax + ux / 2, ay + uy / 2) < 0 ? Math.hypot(ux, uy) : 0;
  crossings.sort((p, q) => p - q);
  let outside = 0;
  for (let i = 0; i + 1 < crossings.length; i++) {
    const t = (crossings[i] + crossings[i + 1]) / 2;
    if (signedClearance(segments, ax + t * ux, ay + t * uy) < 0) outside += (crossings[i + 1] - crossings[i]) * Math.hypot(ux, uy);
  }
  return outside;
}
