import type { PickedPart } from '../types.ts';
import { HoneError } from '../errors.ts';
import { pickPart } from '../pick/pickPart.ts';
import { jointRegion } from '../pick/jointRegion.ts';
import { locateTriangle } from '../pick/locateTriangle.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { MergedPieces } from './mergePieces.ts';

/** A pick on merged pieces: the paper's pick (merged ids) and the piece it was made on. */
export interface PiecePick extends PickedPart {
  /** The piece under the click (index into the merged pieces). */
  readonly piece: number;
}

/** Where the pieces are when picked, and how to orient the pick. */
export interface PickPieceOptions {
  /** Posed merged mesh vertices `[x0, y0, ...]`, image pixels; default the rest vertices. */
  readonly vertices?: Float64Array;
  /** Posed merged joints `[x0, y0, ...]`, image pixels; default the rest joints. */
  readonly joints?: Float64Array;
  /**
   * A hierarchy over the merged skeleton (`buildPiecesHierarchy`): in a piece other than the root's, a pick
   * whose pivot is its bone's tail is turned round (pivot = head), so that the part away from where the piece
   * hangs turns and the rest of the figure stays; absent: the paper's pick exactly.
   */
  readonly hierarchy?: BoneHierarchy;
}

/**
 * The paper's pick on whichever piece lies under a click: the piece of the triangle holding (x, y) (the
 * nearest triangle when none holds it), then `pickPart` on that piece's bones only, so a hat's click never
 * picks the body's nearest bone. Ids are the merged ones (`mergePieces`).
 * @param merged The merged pieces.
 * @param x Click x in image pixels (origin top-left, y down).
 * @param y Click y in image pixels.
 * @param options Posed positions and orientation (see `PickPieceOptions`).
 * @returns The pick and its piece.
 * @throws HoneError `BAD_COORDINATES` for a non-finite click; `NO_SKELETON` when the piece has no bone.
 * @example const part = pickPiecePart(mergePieces(rig.pieces), 120, 40); part.piece
 */
export function pickPiecePart(merged: MergedPieces, x: number, y: number, options: PickPieceOptions = {}): PiecePick {
  if (!Number.isFinite(x) || !Number.isFinite(y)) throw new HoneError('BAD_COORDINATES', `click (${x}, ${y}) is not a finite point`);
  const vertices = options.vertices ?? merged.mesh.vertices;
  const joints = options.joints ?? merged.skeleton.joints;
  const t = locateTriangle(vertices, merged.mesh.triangles, x, y);
  const piece = t < 0 ? 0 : merged.trianglePiece[t];
  const b0 = merged.boneStarts[piece];
  const b1 = merged.boneStarts[piece + 1];
  const skeleton = { ...merged.skeleton, joints, bones: merged.skeleton.bones.subarray(2 * b0, 2 * b1) };
  const mesh = { ...merged.mesh, vertices };
  const cuts = pieceCuts(merged, piece);
  const picked = pickPart(skeleton, mesh, x, y, cuts.length ? cuts : undefined);
  const part: PiecePick = { ...picked, bone: picked.bone + b0, piece };
  const h = options.hierarchy;
  if (!h || merged.jointPiece[h.root] === piece || h.boneTail[part.bone] !== part.pivotJoint) return part;
  // Turned round: the head (where the piece hangs) is the pivot, the part beyond it towards the tail moves.
  const pivotJoint = part.tipJoint;
  const tipJoint = part.pivotJoint;
  const triangles = jointRegion(skeleton, mesh, pivotJoint, tipJoint, cuts.length ? cuts : undefined);
  return { ...part, pivotJoint, tipJoint, triangles };
}

/** The merged loop cuts whose chord lies in the piece. */
function pieceCuts(merged: MergedPieces, piece: number): Uint32Array {
  const v0 = merged.vertexStarts[piece];
  const v1 = merged.vertexStarts[piece + 1];
  const out: number[] = [];
  for (let i = 0; i + 1 < merged.loopCuts.length; i += 2) {
    if (merged.loopCuts[i] >= v0 && merged.loopCuts[i] < v1) out.push(merged.loopCuts[i], merged.loopCuts[i + 1]);
  }
  return Uint32Array.from(out);
}

