// Test-only checks of a triangulation's Delaunay property.
import { incircle } from 'robust-predicates';
import type { TriMesh } from '../../src/types.ts';

/**
 * Counts interior edges that are not locally Delaunay (the opposite vertex strictly inside the circumcircle);
 * `strict` also counts cocircular ones, so 0 then means the CDT is unique.
 */
export function nonDelaunayEdges(mesh: TriMesh, strict = false): number {
  const { vertices: p, triangles: T, neighbors: N } = mesh;
  let bad = 0;
  for (let e = 0; e < T.length; e++) {
    const u = N[e];
    if (u < 0) continue;
    const t = (e / 3) | 0;
    const a = T[e], b = T[3 * t + ((e + 1) % 3)], c = T[3 * t + ((e + 2) % 3)];
    let d = -1;
    for (let k = 0; k < 3; k++) if (T[3 * u + k] !== a && T[3 * u + k] !== b) d = T[3 * u + k];
    // robust-predicates' incircle is negative when d is inside the circle of a, b, c (orient2d > 0 order).
    const inside = incircle(p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1], p[2 * c], p[2 * c + 1], p[2 * d], p[2 * d + 1]);
    if (strict ? inside <= 0 : inside < -roundingSlack(p, a, b, c, d)) bad++;
  }
  return bad;
}

/**
 * delaunator decides in-circle in floating point, so a near-cocircular quadruple may be on the wrong
 * side by rounding: allow 1e-12 of the determinant's scale (the fourth power of the quad's size).
 */
function roundingSlack(p: Float64Array, a: number, b: number, c: number, d: number): number {
  const size = Math.max(...[b, c, d].map((v) => Math.hypot(p[2 * v] - p[2 * a], p[2 * v + 1] - p[2 * a + 1])));
  return 1e-12 * size ** 4;
}

