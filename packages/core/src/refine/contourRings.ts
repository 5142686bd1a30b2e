import type { TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';

/**
 * The contour rings of a CDT, read off its boundary edges (`neighbors` -1): the outer polygon and each hole.
 *
 * `triangulatePolygon` numbers the polygon's points first, then each hole's points in order, so every ring is
 * a run of consecutive vertex ids whose edges join id i to i + 1, closed by one edge from the run's last id
 * back to its first. A boundary edge joining ids more than 1 apart is such a closing edge and marks a run.
 * @param cdt The contour CDT (vertices `[x0, y0, ...]`, image pixels; `neighbors` -1 on contour edges).
 * @returns Ring starts: ring r holds the vertex ids `starts[r] .. starts[r + 1] - 1`; `starts[0] = 0` and the
 *   last entry is the vertex count, so a CDT without holes gives `[0, n]`.
 * @throws HoneError `TRIANGULATION_FAILED` when the boundary edges do not make such consecutive runs.
 * @example contourRings(rig.mesh) // [0, 120, 131] for an outline of 120 points and one hole of 11
 */
export function contourRings(cdt: TriMesh): Uint32Array {
  const n = cdt.vertices.length >> 1;
  const { triangles, neighbors } = cdt;
  const lastOf = new Int32Array(n).fill(-1);
  let closing = 0;
  for (let e = 0; e < triangles.length; e++) {
    if (neighbors[e] >= 0) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    if (Math.abs(a - b) === 1) continue;
    lastOf[Math.min(a, b)] = Math.max(a, b);
    closing++;
  }
  const starts: number[] = [];
  let at = 0;
  while (at < n) {
    const last = lastOf[at];
    if (last < at + 2) throw new HoneError('TRIANGULATION_FAILED', `the CDT's contour has no ring starting at vertex ${at}`);
    starts.push(at);
    at = last + 1;
  }
  if (starts.length !== closing) throw new HoneError('TRIANGULATION_FAILED', 'the CDT\'s boundary edges do not form consecutive rings');
  starts.push(n);
  return Uint32Array.from(starts);
}
