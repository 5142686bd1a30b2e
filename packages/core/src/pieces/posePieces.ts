import type { ChordalAxis, ClassifiedMesh, Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';
import { rotatePart } from '../deform/rotatePart.ts';
import { locateTriangle } from '../pick/locateTriangle.ts';
import { mergePieces, type MergedPieces } from './mergePieces.ts';
import { pickPiecePart, type PiecePick } from './pickPiecePart.ts';

/** The parts of a rig that posing its pieces reads (a `Rig` built with `pieces: true`, or read from JSON). */
export interface PiecesRig {
  readonly pieces: readonly { readonly mesh: ClassifiedMesh; readonly axis: ChordalAxis; readonly skeleton: Skeleton; readonly loopCuts?: Uint32Array }[];
  /** Pieces hung on bones of others (`attachPiece`): piece and target index `pieces`, bone the target's, anchor (x, y) in image pixels. */
  readonly attachments: readonly { readonly piece: number; readonly target: number; readonly bone: number; readonly x: number; readonly y: number }[];
}

/** Every piece posed by one click and one turn, as one mesh (`mergePieces`) ready for `posePicture`. */
export interface PosedPieces {
  /** The pieces merged (rest mesh, skeleton, which piece each triangle is). */
  readonly merged: MergedPieces;
  /** The pick: bone, pivot and tip joints, region (merged ids) and the piece clicked. */
  readonly part: PiecePick;
  /** Rest vertices `[x0, y0, ...]` of the merged mesh, image pixels. */
  readonly rest: Float64Array;
  /** Posed vertices, same layout. */
  readonly deformed: Float64Array;
  /** The merged mesh's triangles, 3 vertex ids each. */
  readonly triangles: Uint32Array;
  /** Per piece, 1 when it moved with the attachment chain (the clicked piece's region counts as its own move). */
  readonly followed: Uint8Array;
}

/**
 * Poses several pieces with the paper's one click and one turn: the piece under the click (x, y) is picked
 * (`pickPiecePart`) and its region turns rigidly by `angle` about the pivot; a piece attached to a bone follows
 * that bone rigidly (the same turn) when the bone's anchor lies in what moved, i.e. the anchor's triangle is in
 * the region or in a piece that itself follows, down chains of attachments; every other piece stays still.
 * A piece attached to a bone is never split: it moves whole.
 * @param rig The pieces and attachments (image pixels, origin top-left, y down).
 * @param x Click x in image pixels.
 * @param y Click y in image pixels.
 * @param angle Turn in radians, positive = clockwise on screen.
 * @returns The merged rest and posed mesh, the pick, and which pieces followed.
 * @throws HoneError `BAD_COORDINATES` for a non-finite click; `BAD_ARGUMENT` for a non-finite angle or an
 *   attachment that names no piece; `NO_SKELETON` when the clicked piece has no bone.
 * @example const posed = posePieces(rig, 120, 40, Math.PI / 6); posePicture(picture, mask, posed.rest, posed.deformed, posed.triangles)
 */
export function posePieces(rig: PiecesRig, x: number, y: number, angle: number): PosedPieces {
  const count = rig.pieces.length;
  for (const a of rig.attachments) {
    if (!(a.piece >= 0 && a.piece < count && a.target >= 0 && a.target < count)) {
      throw new HoneError('BAD_ARGUMENT', `attachment of piece ${a.piece} to piece ${a.target}: the rig has pieces 0 to ${count - 1}`);
    }
  }
  const merged = mergePieces(rig.pieces);
  const part = pickPiecePart(merged, x, y);
  const { vertices, triangles } = merged.mesh;
  const px = merged.skeleton.joints[2 * part.pivotJoint];
  const py = merged.skeleton.joints[2 * part.pivotJoint + 1];
  const moved = new Uint8Array(triangles.length / 3);
  for (const t of part.triangles) moved[t] = 1;
  const followed = followers(rig, merged, moved, part.piece);
  const region: number[] = Array.from(part.triangles);
  for (let p = 0; p < count; p++) {
    if (followed[p]) for (let t = merged.triangleStarts[p]; t < merged.triangleStarts[p + 1]; t++) region.push(t);
  }
  const deformed = rotatePart(vertices, triangles, Uint32Array.from(region).sort(), px, py, angle);
  return { merged, part, rest: vertices, deformed, triangles, followed };
}

/** Per piece, 1 when an attachment chain carries it with the moved triangles (marked in `moved` as found). */
function followers(rig: PiecesRig, merged: MergedPieces, moved: Uint8Array, clicked: number): Uint8Array {
  const followed = new Uint8Array(rig.pieces.length);
  const anchors = rig.attachments.map((a) => anchorTriangle(merged, a.target, a.x, a.y));
  // Chains settle in at most one pass per piece.
  for (let changed = true; changed; ) {
    changed = false;
    rig.attachments.forEach((a, i) => {
      if (followed[a.piece] || a.piece === clicked || anchors[i] < 0 || !moved[anchors[i]]) return;
      followed[a.piece] = 1;
      moved.fill(1, merged.triangleStarts[a.piece], merged.triangleStarts[a.piece + 1]);
      changed = true;
    });
  }
  return followed;
}

/** The merged id of the target piece's triangle holding (or nearest) the anchor, -1 for an empty piece. */
function anchorTriangle(merged: MergedPieces, piece: number, x: number, y: number): number {
  const t0 = merged.triangleStarts[piece];
  const own = merged.mesh.triangles.subarray(3 * t0, 3 * merged.triangleStarts[piece + 1]);
  const t = locateTriangle(merged.mesh.vertices, own, x, y);
  return t < 0 ? -1 : t + t0;
}
