import type { Skeleton, TriMesh } from '../types.ts';
import { jointRegion } from '../pick/jointRegion.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';

/**
 * Labels every contour-CDT triangle with the bone whose part it belongs to, by the paper's own regions.
 *
 * Bone k's region is what a pick of k with its head as pivot moves (`partRegion`: the CDT subtree beyond the
 * head's triangle towards the tail). Bones are labelled parents first, so a child's region (inside its
 * parent's) overwrites it: each triangle ends up with the deepest bone whose region holds it, i.e. the limb
 * segment it lies on. Triangles in no region (the root's own triangle, where the root's bones meet) get -1.
 * @param cdt The contour CDT the skeleton was built on.
 * @param skeleton The skeleton (joints in image pixels, `jointTriangles` into `cdt`).
 * @param hierarchy From `buildBoneHierarchy` on `skeleton`.
 * @returns One bone id per CDT triangle, or -1.
 * @example labelBoneRegions(rig.mesh, rig.skeleton, h)[t] // bone of CDT triangle t
 */
export function labelBoneRegions(cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy): Int32Array {
  const labels = new Int32Array(cdt.triangles.length / 3).fill(-1);
  for (let i = 0; i < hierarchy.order.length; i++) {
    const k = hierarchy.order[i];
    const region = jointRegion(skeleton, cdt, hierarchy.boneHead[k], hierarchy.boneTail[k]);
    // Only the parent's own triangles can pass to the child: a joint triangle on the wrong side (which
    // makes a region reach back into the body) then cannot take the body away from its bone.
    const parent = hierarchy.boneParent[k];
    for (let r = 0; r < region.length; r++) if (labels[region[r]] === parent) labels[region[r]] = k;
  }
  return labels;
}
