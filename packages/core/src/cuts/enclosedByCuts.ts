import type { TriMesh } from '../types.ts';
import { insideRing } from './insideRing.ts';

/**
 * The triangles a cut outlines: those whose centre lies inside a cut's centre line closed by its chord (the
 * outline of an arm drawn over the body, from the shoulder round the hand and back, closed across the shoulder).
 * These are the parts a cut hides the body with, drawn in front of it by default; a straight cut encloses none.
 * @param mesh The contour CDT (`vertices` image pixels).
 * @param cuts The cuts' centre lines (`Rig.cuts`), `[x0, y0, ...]` image pixels each.
 * @returns One byte per triangle: the 1-based index of the first cut enclosing it, or 0. Never throws.
 * @example enclosedByCuts(rig.mesh, rig.cuts).filter((c) => c > 0).length // the arm's triangles
 */
export function enclosedByCuts(mesh: TriMesh, cuts: readonly Float64Array[]): Uint8Array {
  const { vertices, triangles } = mesh;
  const out = new Uint8Array(triangles.length / 3);
  if (cuts.length === 0) return out;
  for (let t = 0; t < out.length; t++) {
    const a = triangles[3 * t];
    const b = triangles[3 * t + 1];
    const c = triangles[3 * t + 2];
    const x = (vertices[2 * a] + vertices[2 * b] + vertices[2 * c]) / 3;
    const y = (vertices[2 * a + 1] + vertices[2 * b + 1] + vertices[2 * c + 1]) / 3;
    for (let k = 0; k < cuts.length && k < 255; k++) {
      if (cuts[k].length >= 6 && insideRing(cuts[k], x, y)) {
        out[t] = k + 1;
        break;
      }
    }
  }
  return out;
}
