import type { Rig } from './buildRig.ts';
import { HoneError } from '../errors.ts';

/**
 * A piece of the rig hung on a bone of another piece: when posing, the attached piece moves rigidly with that
 * bone (the bone's transform applies to all of the piece's vertices). Piece indices are into `Rig.pieces`
 * (0 = the main piece, the rig's top level).
 */
export interface PieceAttachment {
  /** The attached piece. */
  readonly piece: number;
  /** The piece whose skeleton holds the bone. */
  readonly target: number;
  /** The bone, an index into `rig.pieces[target].skeleton.bones` pairs. */
  readonly bone: number;
  /** The point of the bone nearest the attached piece's centroid, at rest: x in image pixels. */
  readonly x: number;
  /** The anchor's y in image pixels. */
  readonly y: number;
}

/**
 * Attaches piece `pieceIndex` to bone `bone` of piece `targetPieceIndex`; returns the attachment, to be added to
 * `rig.attachments` (the rig is not changed): `{ ...rig, attachments: [...rig.attachments, attachPiece(rig, 1, 0, 4)] }`.
 * @param rig A rig built with `pieces: true` (or read back from JSON).
 * @param pieceIndex The piece to attach, index into `rig.pieces`.
 * @param targetPieceIndex The piece holding the bone, another index into `rig.pieces`.
 * @param bone A bone of the target piece's skeleton; -1 picks the bone nearest the attached piece's centroid.
 * @returns The attachment with its anchor (image pixels).
 * @throws HoneError `BAD_ARGUMENT` when an index is out of range, the two pieces are the same, or the target has no bone.
 * @example attachPiece(rig, 1, 0, -1) // the hat hangs on the bone nearest it
 */
export function attachPiece(rig: Rig, pieceIndex: number, targetPieceIndex: number, bone: number): PieceAttachment {
  const count = rig.pieces.length;
  const valid = (i: number) => Number.isInteger(i) && i >= 0 && i < count;
  if (!valid(pieceIndex) || !valid(targetPieceIndex)) {
    throw new HoneError('BAD_ARGUMENT', `pieces ${pieceIndex} and ${targetPieceIndex}: the rig has pieces 0 to ${count - 1}`);
  }
  if (pieceIndex === targetPieceIndex) throw new HoneError('BAD_ARGUMENT', `piece ${pieceIndex} cannot be attached to itself`);
  const { skeleton } = rig.pieces[targetPieceIndex];
  const boneCount = skeleton.bones.length >> 1;
  if (boneCount === 0) throw new HoneError('BAD_ARGUMENT', `piece ${targetPieceIndex} has no bone to attach to`);
  const [cx, cy] = centroid(rig.pieces[pieceIndex].polygon.points);
  const chosen = bone === -1 ? nearestBone(skeleton.joints, skeleton.bones, cx, cy) : bone;
  if (!Number.isInteger(chosen) || chosen < 0 || chosen >= boneCount) {
    throw new HoneError('BAD_ARGUMENT', `bone ${bone}: piece ${targetPieceIndex} has bones 0 to ${boneCount - 1}`);
  }
  const [x, y] = nearestOnBone(skeleton.joints, skeleton.bones, chosen, cx, cy);
  return { piece: pieceIndex, target: targetPieceIndex, bone: chosen, x, y };
}

/** Area centroid of a polygon `[x0, y0, ...]` (its mean point when the area is 0). */
function centroid(p: Float64Array): [number, number] {
  const n = p.length >> 1;
  let twice = 0;
  let sx = 0;
  let sy = 0;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const cross = p[2 * j] * p[2 * i + 1] - p[2 * i] * p[2 * j + 1];
    twice += cross;
    sx += (p[2 * j] + p[2 * i]) * cross;
    sy += (p[2 * j + 1] + p[2 * i + 1]) * cross;
  }
  if (twice !== 0) return [sx / (3 * twice), sy / (3 * twice)];
  let mx = 0;
  let my = 0;
  for (let i = 0; i < n; i++) {
    mx += p[2 * i] / n;
    my += p[2 * i + 1] / n;
  }
  return [mx, my];
}

function nearestOnBone(joints: Float64Array, bones: Uint32Array, k: number, x: number, y: number): [number, number] {
  const ax = joints[2 * bones[2 * k]];
  const ay = joints[2 * bones[2 * k] + 1];
  const ex = joints[2 * bones[2 * k + 1]] - ax;
  const ey = joints[2 * bones[2 * k + 1] + 1] - ay;
  const lengthSquared = ex * ex + ey * ey;
  const s = lengthSquared > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / lengthSquared)) : 0;
  return [ax + s * ex, ay + s * ey];
}

function nearestBone(joints: Float64Array, bones: Uint32Array, x: number, y: number): number {
  let best = 0;
  let bestDistance = Infinity;
  for (let k = 0; k < bones.length >> 1; k++) {
    const [px, py] = nearestOnBone(joints, bones, k, x, y);
    const d = Math.hypot(px - x, py - y);
    if (d < bestDistance) {
      bestDistance = d;
      best = k;
    }
  }
  return best;
}
