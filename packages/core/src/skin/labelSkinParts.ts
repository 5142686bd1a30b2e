import type { Skeleton, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { DeformationMesh } from '../refine/refineMesh.ts';
import { labelBoneRegions } from './labelBoneRegions.ts';
import { cutPartsAtJoints } from './cutPartsAtJoints.ts';

/**
 * The part each deformation-mesh vertex belongs to: the paper's pick region of its CDT triangle
 * (`labelBoneRegions`), with each part's border moved onto its limb root where that is nearer the pivot
 * (`cutPartsAtJoints`). Shared by the smooth and the jointed skins, so both turn the same parts.
 * @param mesh The deformation mesh (`refineMesh` of `cdt`), image pixels.
 * @param cdt The contour-only CDT the skeleton was built on.
 * @param skeleton The skeleton (joints in image pixels).
 * @param hierarchy From `buildBoneHierarchy` on `skeleton`.
 * @returns Per mesh vertex, its bone id, or -1 for the root's own part.
 * @throws HoneError `BAD_ARGUMENT` when a vertex's `cdtTriangle` is not a triangle of `cdt`.
 * @example const labels = labelSkinParts(deformation, rig.mesh, rig.skeleton, hierarchy)
 */
export function labelSkinParts(mesh: DeformationMesh, cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy): Int32Array {
  const cdtCount = cdt.triangles.length / 3;
  const vertexCount = mesh.vertices.length >> 1;
  const triangleLabels = labelBoneRegions(cdt, skeleton, hierarchy);
  const labels = new Int32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    const t = mesh.cdtTriangle[v];
    if (!(t >= 0 && t < cdtCount)) throw new HoneError('BAD_ARGUMENT', `mesh vertex ${v} links to CDT triangle ${t} of ${cdtCount}`);
    labels[v] = triangleLabels[t];
  }
  return cutPartsAtJoints(mesh, cdt.vertices, labels, skeleton.joints, hierarchy);
}
