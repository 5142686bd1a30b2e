import type { Skeleton, TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { SkinWeights } from '../skin/computeSkinWeights.ts';
import { labelBoneRegions } from '../skin/labelBoneRegions.ts';
import { partWeights } from '../skin/partWeights.ts';

/**
 * Rigid skinning weights on the contour CDT: each vertex 1.0 to the deepest bone whose pick region holds
 * one of its triangles (as the paper's `rotatePart` moves every vertex of a region), else to the root's
 * transform (id `boneCount`).
 * @param cdt The contour CDT (image pixels).
 * @param skeleton The skeleton built on it.
 * @param hierarchy From `buildBoneHierarchy`.
 * @returns Weights in `SkinWeights` layout: slot 0 weight 1, slots 1–3 bone 0 weight 0.
 * @example rigidSkinWeights(rig.mesh, rig.skeleton, hierarchy).bones[4 * v] // bone of vertex v
 */
export function rigidSkinWeights(cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy): SkinWeights {
  const boneCount = hierarchy.boneHead.length;
  const labels = labelBoneRegions(cdt, skeleton, hierarchy);
  const depth = boneDepths(hierarchy);
  const vertexCount = cdt.vertices.length >> 1;
  const best = new Int32Array(vertexCount).fill(-1);
  for (let t = 0; t < labels.length; t++) {
    const label = labels[t];
    if (label < 0) continue;
    for (let k = 0; k < 3; k++) {
      const v = cdt.triangles[3 * t + k];
      if (best[v] < 0 || depth[label] > depth[best[v]]) best[v] = label;
    }
  }
  return partWeights(best, boneCount);
}

function boneDepths(hierarchy: BoneHierarchy): Int32Array {
  const depth = new Int32Array(hierarchy.boneHead.length);
  for (let i = 0; i < hierarchy.order.length; i++) {
    const k = hierarchy.order[i];
    const parent = hierarchy.boneParent[k];
    depth[k] = parent < 0 ? 1 : depth[parent] + 1;
  }
  return depth;
}
