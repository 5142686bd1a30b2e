import type { TriMesh } from '../types.ts';
import type { PoseDepth } from '../render/posePicture.ts';
import { segmentDistance } from './segmentDistance.ts';

/**
 * The depth order of a picked part for `posePicture`: a part that a cut outlines (its region borders a slit)
 * lies over the body, so it goes in layer `layer` (default 1: in front) and the place it leaves is filled
 * from the body; any other part is the paper's (one layer, nothing hidden) and gets `{}`.
 * @param mesh The contour CDT (`neighbors` -1 on contour edges, slits included), image pixels.
 * @param cuts The cuts' centre lines (`Rig.cuts`), `[x0, y0, ...]` image pixels each.
 * @param region The picked part's triangle ids (`PickedPart.triangles`).
 * @param layer The part's layer: above 0 in front of the body, below 0 behind it. Default 1.
 * @returns `{ layers, hidesBody }` per triangle of `mesh` for a cut part, else `{}`. Never throws.
 * @example posePicture(picture, mask, rest, deformed, mesh.triangles, cutPartDepth(rig.mesh, rig.cuts, part.triangles))
 */
export function cutPartDepth(mesh: TriMesh, cuts: readonly Float64Array[], region: Uint32Array, layer = 1): PoseDepth {
  if (cuts.length === 0 || region.length === 0 || !bordersSlit(mesh, cuts, region)) return {};
  const count = mesh.triangles.length / 3;
  const layers = new Int32Array(count);
  const hidesBody = new Uint8Array(count);
  for (const t of region) {
    layers[t] = layer;
    hidesBody[t] = 1;
  }
  return { layers, hidesBody };
}

/** True when a contour edge of a region triangle lies along a cut (its midpoint within a pixel of a centre line). */
function bordersSlit(mesh: TriMesh, cuts: readonly Float64Array[], region: Uint32Array): boolean {
  const { vertices, triangles, neighbors } = mesh;
  for (const t of region) {
    for (let k = 0; k < 3; k++) {
      if (neighbors[3 * t + k] >= 0) continue;
      const a = triangles[3 * t + k];
      const b = triangles[3 * t + ((k + 1) % 3)];
      const mx = (vertices[2 * a] + vertices[2 * b]) / 2;
      const my = (vertices[2 * a + 1] + vertices[2 * b + 1]) / 2;
      for (const cut of cuts) {
        for (let i = 2; i + 1 < cut.length; i += 2) {
          if (segmentDistance(mx, my, cut[i - 2], cut[i - 1], cut[i], cut[i + 1]) <= 1) return true;
        }
      }
    }
  }
  return false;
}
