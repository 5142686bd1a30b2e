/**
 * Several pieces in one editor rig: the worker merges every piece into one mesh and one skeleton (core's
 * `mergePieces`), and the rig keeps where each piece's ids lie and which piece hangs on which bone. An attachment
 * is a link bone appended to the skeleton (core's `linkPieces`), so the hierarchy, posing and skinning carry the
 * attached piece with its bone; picking stays on the clicked piece's own bones (core's `pickPiecePart`).
 */
import type { PickedPart } from '../../../core/src/types.ts';
import type { MergedPieces } from '../../../core/src/pieces/mergePieces.ts';
import { linkPieces, type PieceLink } from '../../../core/src/pieces/linkPieces.ts';
import { buildPiecesHierarchy } from '../../../core/src/pieces/buildPiecesHierarchy.ts';
import { labelPieceRegions } from '../../../core/src/pieces/labelPieceRegions.ts';
import { pickPiecePart, type PiecePick } from '../../../core/src/pieces/pickPiecePart.ts';
import type { BoneHierarchy } from '../../../core/src/hierarchy/buildBoneHierarchy.ts';
import type { RigData } from './types.ts';
import type { DeformationMesh } from '../../../core/src/refine/refineMesh.ts';
import type { SkinWeights } from '../../../core/src/skin/computeSkinWeights.ts';

/** Where each piece's ids lie in a merged rig, and the attachments (merged ids, image pixels). */
export interface PieceLayout
  extends Pick<MergedPieces, 'trianglePiece' | 'jointPiece' | 'vertexStarts' | 'triangleStarts' | 'jointStarts' | 'boneStarts'> {
  /** One per link bone: bones from `boneStarts[pieceCount]` on are the links, in this order. */
  readonly links: readonly PieceLink[];
}

/** The layout of merged pieces, without attachments. */
export function layoutOf(merged: MergedPieces): PieceLayout {
  const { trianglePiece, jointPiece, vertexStarts, triangleStarts, jointStarts, boneStarts } = merged;
  return { trianglePiece, jointPiece, vertexStarts, triangleStarts, jointStarts, boneStarts, links: [] };
}

/** Number of pieces of a rig (1 for a rig without pieces). */
export function pieceCount(rig: RigData | null | undefined): number {
  return rig?.pieces ? rig.pieces.jointStarts.length - 1 : rig ? 1 : 0;
}

/** The rig's hierarchy over every piece, attached pieces hanging from their bones. */
export function piecesHierarchy(rig: RigData & { pieces: PieceLayout }, root?: number): BoneHierarchy {
  return buildPiecesHierarchy(rig.skeleton, rig.pieces, rig.pieces.links.map((l) => l.bone), root);
}

/** Per contour-CDT triangle, the bone it moves with (links carry attached pieces), or -1. */
export function pieceLabels(rig: RigData & { pieces: PieceLayout }, hierarchy: BoneHierarchy): Int32Array {
  const p = rig.pieces;
  return labelPieceRegions(rig.mesh, rig.skeleton, hierarchy, p.trianglePiece, p.boneStarts[p.boneStarts.length - 1]);
}

/** The paper's pick on the piece under (x, y), at the posed positions. */
export function pickPieceAt(rig: RigData & { pieces: PieceLayout }, vertices: Float64Array, joints: Float64Array, hierarchy: BoneHierarchy | undefined, x: number, y: number): PiecePick {
  return pickPiecePart(mergedOf(rig), x, y, { vertices, joints, hierarchy });
}

/**
 * The rig with piece `piece` hung on merged bone `bone` (replacing its earlier attachment), anchored at (x, y).
 * @throws HoneError `BAD_ARGUMENT` (core's `linkPieces`) for a bone of the piece itself.
 */
export function attachedRig(rig: RigData & { pieces: PieceLayout }, piece: number, bone: number, x: number, y: number): RigData {
  const links = [...rig.pieces.links.filter((l) => l.piece !== piece), { piece, bone, x, y }];
  return { ...rig, skeleton: linkPieces(rig.skeleton, rig.pieces, links), pieces: { ...rig.pieces, links } };
}

/** The piece a pick was made on (0 for a rig without pieces or a pick without a piece). */
export function pieceOfPick(part: PickedPart | null): number {
  return part && 'piece' in part ? (part as PiecePick).piece : 0;
}

function mergedOf(rig: RigData & { pieces: PieceLayout }): MergedPieces {
  return { ...rig.pieces, mesh: rig.mesh, axis: rig.axis, skeleton: rig.skeleton, loopCuts: new Uint32Array(0) };
}

/**
 * Smooth weights for a merged rig: core's blends for the vertices of pieces that hang on nothing, the rigid
 * weights (their bone, or the link carrying them) for attached pieces, whose bones core's blends do not see
 * as carried by the link.
 */
export function pieceSkinWeights(mesh: DeformationMesh, layout: PieceLayout, smooth: SkinWeights, rigid: SkinWeights): SkinWeights {
  if (layout.links.length === 0) return smooth;
  const attached = new Set(layout.links.map((l) => l.piece));
  const bones = smooth.bones.slice();
  const weights = smooth.weights.slice();
  const n = smooth.bonesPerVertex;
  for (let v = 0; v < mesh.vertices.length >> 1; v++) {
    if (!attached.has(layout.trianglePiece[mesh.cdtTriangle[v]])) continue;
    for (let s = 0; s < n; s++) {
      bones[n * v + s] = s < rigid.bonesPerVertex ? rigid.bones[rigid.bonesPerVertex * v + s] : 0;
      weights[n * v + s] = s < rigid.bonesPerVertex ? rigid.weights[rigid.bonesPerVertex * v + s] : 0;
    }
  }
  return { ...smooth, bones, weights };
}

/**
 * Jointed-skin parts for a merged rig: core's skin parts (`labelSkinParts`) for the vertices of pieces that hang
 * on nothing, and for attached pieces each vertex's rigid bone (their bone, or the link carrying them), as in
 * `pieceSkinWeights`.
 * @param parts Per deformation vertex, its skin part's bone or -1.
 * @param rigidParts Per deformation vertex, its rigid region's bone or -1.
 */
export function attachedPieceParts(mesh: DeformationMesh, layout: PieceLayout, parts: Int32Array, rigidParts: Int32Array): Int32Array {
  if (layout.links.length === 0) return parts;
  const attached = new Set(layout.links.map((l) => l.piece));
  const out = parts.slice();
  for (let v = 0; v < out.length; v++) {
    if (!attached.has(layout.trianglePiece[mesh.cdtTriangle[v]])) continue;
    out[v] = rigidParts[v];
  }
  return out;
}
