import type { TriMesh } from '../types.ts';
import { circumcircle } from './circumcircle.ts';

/**
 * Where a branch joint goes in its junction triangle: the triangle's circumcentre, moved to the nearest point of
 * the triangle when it lies outside (an obtuse triangle). Image pixels.
 *
 * The paper puts branch points in junction triangles and Teddy's axis uses the centroid, but the centroid follows
 * the sampling: where limbs meet, which contour vertex closes a junction triangle changes with a shift of the
 * samples, and the centroid moves by a third of that. The circumcentre is the centre of the triangle's empty
 * circle (Delaunay), a vertex of the samples' Voronoi diagram: the centre of the largest disc touching the three
 * outline points, a point of the shape's medial axis. It moves little when the closing vertex changes (the
 * circle is nearly the same), and where the choice is a tie (four nearly cocircular points, e.g. two arms
 * leaving a torso at the same height) both triangles have nearly the same circumcentre.
 *
 * @param mesh The contour CDT (`vertices` image pixels).
 * @param t The junction triangle.
 * @returns [x, y], inside or on triangle t.
 * @example placeBranchJoint(mesh, 12) // [150.2, 104.9]
 */
export function placeBranchJoint(mesh: TriMesh, t: number): [number, number] {
  const { vertices: v, triangles } = mesh;
  const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
  const [ax, ay] = [v[2 * a], v[2 * a + 1]];
  const [bx, by, cx, cy] = [v[2 * b] - ax, v[2 * b + 1] - ay, v[2 * c] - ax, v[2 * c + 1] - ay];
  const circle = circumcircle(mesh, t);
  if (!circle) return [ax + (bx + cx) / 3, ay + (by + cy) / 3];
  // The nearest-point search works relative to corner a; a centre inside is returned as the circle has it.
  const [ux, uy] = [circle.x - ax, circle.y - ay];
  const [px, py] = nearestInTriangle(ux, uy, bx, by, cx, cy);
  return px === ux && py === uy ? [circle.x, circle.y] : [ax + px, ay + py];
}

/** The point of triangle (0, 0), (bx, by), (cx, cy) nearest (x, y): (x, y) itself when inside. */
function nearestInTriangle(x: number, y: number, bx: number, by: number, cx: number, cy: number): [number, number] {
  const s1 = bx * y - by * x;
  const s2 = (cx - bx) * (y - by) - (cy - by) * (x - bx);
  const s3 = -cx * (y - cy) + cy * (x - cx);
  if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return [x, y];
  let best: [number, number] = [0, 0];
  let bestDistance = Infinity;
  for (const [px, py, qx, qy] of [[0, 0, bx, by], [bx, by, cx, cy], [cx, cy, 0, 0]]) {
    const ex = qx - px;
    const ey = qy - py;
    const length2 = ex * ex + ey * ey;
    const s = length2 > 0 ? Math.max(0, Math.min(1, ((x - px) * ex + (y - py) * ey) / length2)) : 0;
    const nx = px + s * ex;
    const ny = py + s * ey;
    const distance = (nx - x) ** 2 + (ny - y) ** 2;
    if (distance < bestDistance) {
      bestDistance = distance;
      best = [nx, ny];
    }
  }
  return best;
}
