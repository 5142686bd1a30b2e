import type { Skeleton, TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { labelBoneRegions } from '../skin/labelBoneRegions.ts';

/**
 * Labels every triangle of merged pieces with the bone whose part it belongs to: `labelBoneRegions` on each
 * piece's own tree (links left out, so an attached piece's bones are labelled as at a root), then every triangle
 * of an attached piece that no bone of its own claims (where its root's bones meet, or all of it for a piece
 * with one joint) goes to its link bone, so the whole piece moves with the bone it hangs on.
 * @param cdt The merged contour CDT (`mergePieces`).
 * @param skeleton The merged skeleton with its link bones (`linkPieces`), image pixels.
 * @param hierarchy From `buildPiecesHierarchy` on that skeleton.
 * @param trianglePiece Per triangle, its piece (`MergedPieces.trianglePiece`).
 * @param linkStart The first link bone (`boneStarts[pieceCount]`): bones from it on are links.
 * @returns One bone id per triangle, or -1 (a piece hung on nothing, where its root's bones meet).
 * @example labelPieceRegions(rig.mesh, rig.skeleton, h, merged.trianglePiece, merged.boneStarts[n])
 */
export function labelPieceRegions(cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy, trianglePiece: Uint32Array, linkStart: number): Int32Array {
  const boneCount = hierarchy.boneHead.length;
  const boneParent = hierarchy.boneParent.map((parent) => (parent >= linkStart ? -1 : parent));
  const order = hierarchy.order.filter((k) => k < linkStart);
  const labels = labelBoneRegions(cdt, skeleton, { ...hierarchy, boneParent, order });
  // Per piece, the link carrying it: found from the piece of a triangle holding the link's tail joint's bones.
  const carried = new Map<number, number>();
  for (let link = linkStart; link < boneCount; link++) {
    const tail = hierarchy.boneTail[link];
    const t = skeleton.jointTriangles[tail];
    const piece = t >= 0 ? trianglePiece[t] : pieceOfLabel(labels, trianglePiece, hierarchy, tail);
    if (piece >= 0) carried.set(piece, link);
  }
  for (let t = 0; t < labels.length; t++) {
    if (labels[t] >= 0) continue;
    const link = carried.get(trianglePiece[t]);
    if (link !== undefined) labels[t] = link;
  }
  return labels;
}

/** The piece of a triangle labelled with a bone that starts at the joint, or -1. */
function pieceOfLabel(labels: Int32Array, trianglePiece: Uint32Array, hierarchy: BoneHierarchy, joint: number): number {
  for (let t = 0; t < labels.length; t++) if (labels[t] >= 0 && hierarchy.boneHead[labels[t]] === joint) return trianglePiece[t];
  return -1;
}
