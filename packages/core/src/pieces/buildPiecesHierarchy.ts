import type { Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';
import { buildBoneHierarchy, type BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { PieceRanges } from './linkPieces.ts';

/**
 * A bone hierarchy over several pieces' merged skeleton (`mergePieces`, with links from `linkPieces`): a forest,
 * each piece its own tree (`buildBoneHierarchy` on its own bones), and each attached piece hung from the bone it
 * is attached to through its link bone, so turning that bone carries the piece.
 *
 *     body:  root ─ ... ─ neck ──(head bone)── top        hat:  h0 ── h1
 *                                               └──(link)──┘
 *
 * The link's head is its first joint (on the target bone), its tail the attached piece's root (its second
 * joint); the link's parent is the target bone; the attached piece's own bones at its root hang from the link.
 * A piece that is not attached hangs from nothing: it moves only with the whole figure (`root` transform).
 * `root` of the result is the main piece's root: `root` when given, else piece 0's default.
 * @param skeleton The merged skeleton, link bones after every piece's bones (image pixels).
 * @param ranges The pieces' joint and bone ranges (`MergedPieces`).
 * @param linkTargets Per link bone, in order, the merged bone it hangs on.
 * @param root Optional root joint (any piece's joint: that piece's tree hangs from it; it becomes the result's root).
 * @returns The hierarchy; ids are the merged skeleton's.
 * @throws HoneError `NO_SKELETON` without joints; `BAD_ARGUMENT` for a root that is not a joint, a link count that
 *   does not match, or attachments that go round in a cycle.
 * @example const h = buildPiecesHierarchy(linked, merged, [6]); h.boneParent[linkBone] // 6
 */
export function buildPiecesHierarchy(skeleton: Skeleton, ranges: PieceRanges, linkTargets: ArrayLike<number>, root?: number): BoneHierarchy {
  const jointCount = skeleton.joints.length >> 1;
  const boneCount = skeleton.bones.length >> 1;
  const pieceCount = ranges.jointStarts.length - 1;
  const own = ranges.boneStarts[pieceCount];
  if (jointCount === 0) throw new HoneError('NO_SKELETON', 'the skeleton has no joint');
  if (root !== undefined && !(Number.isInteger(root) && root >= 0 && root < jointCount)) throw new HoneError('BAD_ARGUMENT', `root ${root} is not one of the ${jointCount} joints`);
  if (boneCount - own !== linkTargets.length) throw new HoneError('BAD_ARGUMENT', `${boneCount - own} link bones but ${linkTargets.length} link targets`);
  const pieceOfJoint = (j: number) => upperBound(ranges.jointStarts, j) - 1;
  const pieceOfBone = (k: number) => upperBound(ranges.boneStarts, k) - 1;
  // Per piece, the link that carries it (its root is the link's tail) and the piece it hangs on.
  const carrier = new Int32Array(pieceCount).fill(-1);
  for (let i = 0; i < linkTargets.length; i++) carrier[pieceOfJoint(skeleton.bones[2 * (own + i) + 1])] = own + i;
  const jointParent = new Int32Array(jointCount).fill(-1);
  const jointBone = new Int32Array(jointCount).fill(-1);
  const boneHead = new Uint32Array(boneCount);
  const boneTail = new Uint32Array(boneCount);
  const boneParent = new Int32Array(boneCount).fill(-1);
  const order: number[] = [];
  const rootPiece = root === undefined ? 0 : pieceOfJoint(root);
  let mainRoot = -1;
  for (const p of pieceOrder(pieceCount, carrier, (link) => pieceOfBone(linkTargets[link - own]))) {
    const j0 = ranges.jointStarts[p];
    const b0 = ranges.boneStarts[p];
    if (ranges.jointStarts[p + 1] === j0) continue;
    const link = carrier[p];
    const pieceRoot = p === rootPiece && root !== undefined ? root : link >= 0 ? skeleton.bones[2 * link + 1] : undefined;
    const h = buildBoneHierarchy(pieceSkeleton(skeleton, ranges, p), pieceRoot === undefined ? undefined : pieceRoot - j0);
    if (p === rootPiece) mainRoot = h.root + j0;
    if (link >= 0) {
      const head = skeleton.bones[2 * link];
      boneHead[link] = head;
      boneTail[link] = h.root + j0;
      boneParent[link] = linkTargets[link - own];
      jointParent[h.root + j0] = head;
      jointBone[h.root + j0] = link;
      order.push(link);
    }
    for (let j = 0; j < h.jointParent.length; j++) {
      if (h.jointParent[j] >= 0) jointParent[j + j0] = h.jointParent[j] + j0;
      if (h.jointBone[j] >= 0) jointBone[j + j0] = h.jointBone[j] + b0;
    }
    for (let k = 0; k < h.boneHead.length; k++) {
      boneHead[k + b0] = h.boneHead[k] + j0;
      boneTail[k + b0] = h.boneTail[k] + j0;
      boneParent[k + b0] = h.boneParent[k] >= 0 ? h.boneParent[k] + b0 : link;
    }
    for (const k of h.order) order.push(k + b0);
  }
  return { root: mainRoot < 0 ? 0 : mainRoot, jointParent, jointBone, boneHead, boneTail, boneParent, order: Uint32Array.from(order) };
}

/** Pieces in an order where each attached piece comes after the piece it hangs on. */
function pieceOrder(pieceCount: number, carrier: Int32Array, hostOf: (link: number) => number): number[] {
  const order: number[] = [];
  const state = new Uint8Array(pieceCount); // 0 new, 1 on the path, 2 placed
  const visit = (p: number) => {
    if (state[p] === 2) return;
    if (state[p] === 1) throw new HoneError('BAD_ARGUMENT', `the attachments go round in a cycle through piece ${p}`);
    state[p] = 1;
    if (carrier[p] >= 0) visit(hostOf(carrier[p]));
    state[p] = 2;
    order.push(p);
  };
  for (let p = 0; p < pieceCount; p++) visit(p);
  return order;
}

/** Piece p's own skeleton, its ids local (joints and bones shifted down to 0). */
function pieceSkeleton(skeleton: Skeleton, ranges: PieceRanges, p: number): Skeleton {
  const j0 = ranges.jointStarts[p], j1 = ranges.jointStarts[p + 1];
  const b0 = ranges.boneStarts[p], b1 = ranges.boneStarts[p + 1];
  const bones = skeleton.bones.slice(2 * b0, 2 * b1).map((j) => j - j0);
  return {
    joints: skeleton.joints.subarray(2 * j0, 2 * j1),
    jointKinds: skeleton.jointKinds.subarray(j0, j1),
    jointTriangles: skeleton.jointTriangles.subarray(j0, j1),
    bones,
    bonePaths: new Uint32Array(0),
    bonePathStarts: new Uint32Array(b1 - b0 + 1),
  };
}

/** The number of offsets ≤ value (ascending `starts`): value's range is that minus one. */
function upperBound(starts: Uint32Array, value: number): number {
  let lo = 0, hi = starts.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (starts[mid] <= value) lo = mid + 1;
    else hi = mid;
  }
  // Empty ranges share an offset: the last range starting at or before value holds it.
  return lo;
}
