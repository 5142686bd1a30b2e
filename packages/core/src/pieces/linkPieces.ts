import type { Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';

/** One piece hung on a bone of another, in merged ids (`mergePieces`). */
export interface PieceLink {
  /** The attached piece. */
  readonly piece: number;
  /** The bone it hangs on, a merged bone id of another piece. */
  readonly bone: number;
  /** The anchor on that bone, image pixels (`attachPiece`'s x, y). */
  readonly x: number;
  readonly y: number;
}

/** Id ranges of merged pieces (`MergedPieces`' starts): piece p's joints and bones. */
export interface PieceRanges {
  /** `pieceCount + 1` offsets of each piece's joints. */
  readonly jointStarts: Uint32Array;
  /** `pieceCount + 1` offsets of each piece's bones; bones past the last offset are links. */
  readonly boneStarts: Uint32Array;
}

/**
 * The merged skeleton with one link bone per attachment appended after every piece's bones: link i joins the
 * end of `links[i].bone` nearer the anchor to the attached piece's joint nearest the anchor. In a hierarchy
 * (`buildPiecesHierarchy`) the link hangs from the bone and carries the attached piece, so forward kinematics,
 * skinning and drawing treat the attachment as one more bone; picking (`pickPiecePart`) never picks a link.
 * @param skeleton The merged skeleton (`mergePieces`), any links already there dropped first.
 * @param ranges The merged pieces' joint and bone ranges.
 * @param links The attachments, in order.
 * @returns The skeleton with `links.length` bones appended (empty axis paths).
 * @throws HoneError `BAD_ARGUMENT` when a piece or bone is out of range, a piece hangs on its own bone, or a
 *   piece is attached twice or has no joint.
 * @example linkPieces(merged.skeleton, merged, [{ piece: 1, bone: 6, x: 120, y: 70 }])
 */
export function linkPieces(skeleton: Skeleton, ranges: PieceRanges, links: readonly PieceLink[]): Skeleton {
  const pieceCount = ranges.jointStarts.length - 1;
  const own = ranges.boneStarts[pieceCount];
  const { joints } = skeleton;
  const bones = new Uint32Array(2 * (own + links.length));
  bones.set(skeleton.bones.subarray(0, 2 * own));
  const seen = new Set<number>();
  links.forEach((link, i) => {
    const { piece, bone } = link;
    if (!(Number.isInteger(piece) && piece >= 0 && piece < pieceCount) || !(Number.isInteger(bone) && bone >= 0 && bone < own)) {
      throw new HoneError('BAD_ARGUMENT', `attachment of piece ${piece} to bone ${bone}: pieces 0 to ${pieceCount - 1}, bones 0 to ${own - 1}`);
    }
    if (bone >= ranges.boneStarts[piece] && bone < ranges.boneStarts[piece + 1]) throw new HoneError('BAD_ARGUMENT', `piece ${piece} cannot hang on its own bone ${bone}`);
    if (seen.has(piece)) throw new HoneError('BAD_ARGUMENT', `piece ${piece} is attached twice`);
    seen.add(piece);
    const a = skeleton.bones[2 * bone];
    const b = skeleton.bones[2 * bone + 1];
    const end = distance(joints, a, link.x, link.y) <= distance(joints, b, link.x, link.y) ? a : b;
    bones[2 * (own + i)] = end;
    bones[2 * (own + i) + 1] = nearestJoint(joints, ranges.jointStarts[piece], ranges.jointStarts[piece + 1], link.x, link.y, piece);
  });
  const starts = skeleton.bonePathStarts;
  const bonePathStarts = new Uint32Array(own + links.length + 1).fill(starts[own]);
  bonePathStarts.set(starts.subarray(0, own + 1));
  return { ...skeleton, bones, bonePathStarts, bonePaths: skeleton.bonePaths.subarray(0, starts[own]) };
}

function distance(joints: Float64Array, j: number, x: number, y: number): number {
  return Math.hypot(joints[2 * j] - x, joints[2 * j + 1] - y);
}

/** The joint of ids [from, to) nearest (x, y); ties: the lower id. */
function nearestJoint(joints: Float64Array, from: number, to: number, x: number, y: number, piece: number): number {
  if (to <= from) throw new HoneError('BAD_ARGUMENT', `piece ${piece} has no joint to hang by`);
  let best = from;
  for (let j = from + 1; j < to; j++) if (distance(joints, j, x, y) < distance(joints, best, x, y)) best = j;
  return best;
}
