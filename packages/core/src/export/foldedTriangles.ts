import type { TriMesh } from '../types.ts';

/**
 * Counts the triangles a deformation folds or crushes: those whose signed area changes sign, or shrinks
 * below `minRatio` of its rest area (a limb skinned through a large turn collapses before it inverts).
 * @param mesh The rest mesh (image pixels).
 * @param posed Posed positions `[x0, y0, ...]`, same vertex ids.
 * @param minRatio Smallest accepted posed / rest area ratio (default 0.2).
 * @returns The number of folded or crushed triangles (0 = the pose is clean).
 * @example foldedTriangles(puppet.mesh, posePuppet(puppet, pose).vertices) === 0
 */
export function foldedTriangles(mesh: TriMesh, posed: Float64Array, minRatio = 0.2): number {
  const { vertices: rest, triangles } = mesh;
  let count = 0;
  for (let t = 0; t < triangles.length; t += 3) {
    const before = twiceArea(rest, triangles[t], triangles[t + 1], triangles[t + 2]);
    const after = twiceArea(posed, triangles[t], triangles[t + 1], triangles[t + 2]);
    if (before === 0) continue;
    if (after / before < minRatio) count++;
  }
  return count;
}

function twiceArea(p: Float64Array, a: number, b: number, c: number): number {
  return (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1]) - (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]);
}
