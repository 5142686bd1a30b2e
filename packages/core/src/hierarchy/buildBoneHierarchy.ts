import type { Skeleton } from '../types.ts';
import { JointKind } from '../types.ts';
import { HoneError } from '../errors.ts';

/**
 * The skeleton as a tree hanging from a root joint: which way each bone points and what it carries.
 * Joint and bone ids are the skeleton's.
 */
export interface BoneHierarchy {
  /** The root joint: it stays in place unless the whole figure is moved. */
  readonly root: number;
  /** Per joint, its parent joint (the next joint towards the root), -1 for the root and for joints in no bone. */
  readonly jointParent: Int32Array;
  /** Per joint, the bone joining it to its parent, -1 for the root and for joints in no bone. */
  readonly jointBone: Int32Array;
  /** Per bone, its joint nearer the root: the pivot the bone turns about. */
  readonly boneHead: Uint32Array;
  /** Per bone, its joint farther from the root. */
  readonly boneTail: Uint32Array;
  /** Per bone, the bone it hangs from (the one whose tail is this bone's head), -1 for bones at the root. */
  readonly boneParent: Int32Array;
  /** Bone ids, every parent before its children (breadth-first from the root). */
  readonly order: Uint32Array;
}

/**
 * Orients a skeleton into a bone hierarchy rooted at one joint, so that turning a bone carries its children.
 *
 * Default root: the most central branch point, the branch joint whose farthest joint is nearest (distance
 * along the bones, shortest way, in pixels of bone length): for a figure that is the chest or the hips
 * rather than a shoulder, and it does not depend on where the drawing's area happens to be. With no branch
 * joint, the most central joint of any kind (ties: the lower id).
 *
 * Loops (a skeleton round a hole, where a hand on the hip closes a ring) are cut for the hierarchy only:
 * every joint hangs from the root by its shortest chain of bones (ties: the lower bone id), so each loop is
 * cut at the bone farthest from the root round it, where the two ways from the root meet. Such a cut bone
 * stays in `order` after the tree bones, hangs from its head's bone (head = its end nearer the root) and
 * turns like a leaf, but it is not its tail's link: `jointBone[boneTail[k]] !== k`, and the tail joint
 * follows the chain it hangs from. A tree skeleton has no cut bone, and its hierarchy is as before.
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down); its bones must be connected.
 * @param root Optional joint id to hang the tree from instead (any joint: the user may move the root).
 * @returns The hierarchy.
 * @throws HoneError `NO_SKELETON` for a skeleton without joints; `BAD_ARGUMENT` for a root that is not a
 *   joint, or bones that are not all connected.
 * @example const h = buildBoneHierarchy(rig.skeleton); h.boneHead[k] // pivot of bone k
 */
export function buildBoneHierarchy(skeleton: Skeleton, root?: number): BoneHierarchy {
  const jointCount = skeleton.joints.length >> 1;
  const boneCount = skeleton.bones.length >> 1;
  if (jointCount === 0) throw new HoneError('NO_SKELETON', 'the skeleton has no joint');
  if (root !== undefined && !(Number.isInteger(root) && root >= 0 && root < jointCount)) {
    throw new HoneError('BAD_ARGUMENT', `root ${root} is not one of the ${jointCount} joints`);
  }
  const adjacency = buildAdjacency(skeleton.bones, jointCount);
  const top = root ?? centralJoint(skeleton, adjacency);
  const paths = shortestPaths(skeleton.joints, adjacency, top);
  const jointParent = new Int32Array(jointCount).fill(-1);
  const jointBone = new Int32Array(jointCount).fill(-1);
  const boneHead = new Uint32Array(boneCount);
  const boneTail = new Uint32Array(boneCount);
  const boneParent = new Int32Array(boneCount).fill(-1);
  const order = new Uint32Array(boneCount);
  const queue = new Int32Array(jointCount);
  let head = 0;
  let tail = 0;
  let placed = 0;
  queue[tail++] = top;
  while (head < tail) {
    const j = queue[head++];
    for (let p = adjacency.starts[j]; p < adjacency.starts[j + 1]; p++) {
      const bone = adjacency.bones[p];
      const other = adjacency.others[p];
      if (bone === jointBone[j] || paths.via[other] !== bone) continue;
      jointParent[other] = j;
      jointBone[other] = bone;
      boneHead[bone] = j;
      boneTail[bone] = other;
      boneParent[bone] = jointBone[j];
      order[placed++] = bone;
      queue[tail++] = other;
    }
  }
  for (let k = 0; k < boneCount; k++) {
    const a = skeleton.bones[2 * k];
    const b = skeleton.bones[2 * k + 1];
    if (jointBone[a] === k || jointBone[b] === k || !(paths.distance[a] >= 0 && paths.distance[b] >= 0)) continue;
    // A loop's cut bone: it hangs from the chain of its end nearer the root.
    const near = paths.distance[a] < paths.distance[b] || (paths.distance[a] === paths.distance[b] && a < b) ? a : b;
    boneHead[k] = near;
    boneTail[k] = near === a ? b : a;
    boneParent[k] = jointBone[near];
    order[placed++] = k;
  }
  if (placed !== boneCount) throw new HoneError('BAD_ARGUMENT', `${boneCount - placed} bones are not connected to root joint ${top}`);
  return { root: top, jointParent, jointBone, boneHead, boneTail, boneParent, order };
}

interface Adjacency {
  readonly starts: Int32Array;
  readonly bones: Int32Array;
  readonly others: Int32Array;
}

function buildAdjacency(bones: Uint32Array, jointCount: number): Adjacency {
  const starts = new Int32Array(jointCount + 1);
  for (let i = 0; i < bones.length; i++) {
    if (bones[i] >= jointCount) throw new HoneError('BAD_ARGUMENT', `bone ${i >> 1} uses joint ${bones[i]} of ${jointCount}`);
    starts[bones[i] + 1]++;
  }
  for (let j = 0; j < jointCount; j++) starts[j + 1] += starts[j];
  const next = starts.slice(0, jointCount);
  const boneOf = new Int32Array(bones.length);
  const others = new Int32Array(bones.length);
  for (let k = 0; k < bones.length >> 1; k++) {
    const a = bones[2 * k];
    const b = bones[2 * k + 1];
    boneOf[next[a]] = k;
    others[next[a]++] = b;
    boneOf[next[b]] = k;
    others[next[b]++] = a;
  }
  return { starts, bones: boneOf, others };
}

/** The branch joint (else any joint) whose largest bone-length distance to another joint is least. */
function centralJoint(skeleton: Skeleton, adjacency: Adjacency): number {
  const jointCount = skeleton.joints.length >> 1;
  let hasBranch = false;
  for (let j = 0; j < jointCount; j++) if (skeleton.jointKinds[j] === JointKind.branch) hasBranch = true;
  let best = 0;
  let bestEccentricity = Infinity;
  for (let j = 0; j < jointCount; j++) {
    if (hasBranch && skeleton.jointKinds[j] !== JointKind.branch) continue;
    const e = eccentricity(skeleton.joints, adjacency, j);
    if (e < bestEccentricity) {
      bestEccentricity = e;
      best = j;
    }
  }
  return best;
}

/** Largest shortest-way distance along the bones from joint `from` to any joint it reaches. */
function eccentricity(joints: Float64Array, adjacency: Adjacency, from: number): number {
  const { distance } = shortestPaths(joints, adjacency, from);
  let largest = 0;
  for (let j = 0; j < distance.length; j++) largest = Math.max(largest, distance[j]);
  return largest;
}

/**
 * Dijkstra over the bones from joint `from` (bone length in pixels): per joint its distance (-1 when not
 * reached) and the bone it is reached by (-1 for `from` and unreached joints; ties: the lower bone id).
 * Quadratic in the joint count, which stays in the hundreds.
 */
function shortestPaths(joints: Float64Array, adjacency: Adjacency, from: number): { distance: Float64Array; via: Int32Array } {
  const jointCount = joints.length >> 1;
  const distance = new Float64Array(jointCount).fill(Infinity);
  const via = new Int32Array(jointCount).fill(-1);
  const done = new Uint8Array(jointCount);
  distance[from] = 0;
  for (;;) {
    let j = -1;
    for (let i = 0; i < jointCount; i++) if (!done[i] && distance[i] < Infinity && (j < 0 || distance[i] < distance[j])) j = i;
    if (j < 0) break;
    done[j] = 1;
    for (let p = adjacency.starts[j]; p < adjacency.starts[j + 1]; p++) {
      const o = adjacency.others[p];
      if (done[o]) continue;
      const d = distance[j] + Math.hypot(joints[2 * o] - joints[2 * j], joints[2 * o + 1] - joints[2 * j + 1]);
      if (d < distance[o] || (d === distance[o] && adjacency.bones[p] < via[o])) {
        distance[o] = d;
        via[o] = adjacency.bones[p];
      }
    }
  }
  for (let i = 0; i < jointCount; i++) if (distance[i] === Infinity) distance[i] = -1;
  return { distance, via };
}
