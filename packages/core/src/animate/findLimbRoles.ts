import type { Skeleton } from '../types.ts';
import { JointKind } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';

/** A limb: the chain of bones from a branch point (or the root) out to an end joint. */
export interface Limb {
  /** The end joint (the tip: a hand, a foot, the top of the head). */
  readonly end: number;
  /** The joint the limb hangs from: the nearest branch joint towards the root, or the root. */
  readonly base: number;
  /** Bone ids from the base out to the end (upper arm, forearm, ...). */
  readonly bones: readonly number[];
  /** Which side of the root the end lies on, in the picture (image x): a character's own left is the picture's right. */
  readonly side: 'left' | 'right';
  /** Rest direction from base to end, radians, `atan2(dy, dx)` in image pixels (y down: π/2 points down). */
  readonly direction: number;
}

/** Role names a motion asks for. */
export type LimbRole = 'head' | 'arms' | 'legs';

/** The limbs of a skeleton by role. */
export interface LimbRoles {
  /** The hierarchy's root joint: the body. */
  readonly root: number;
  readonly head: Limb | null;
  /** At most one per side, picture-left first. */
  readonly arms: readonly Limb[];
  /** Picture-left first. */
  readonly legs: readonly Limb[];
  /** Every other limb (a tail, ears, pigtails, a skirt's corners). */
  readonly other: readonly Limb[];
  /** The roles no limb took: a motion that needs one substitutes (see `createMotion`). */
  readonly missing: readonly LimbRole[];
}

/** A leg points at most this far from straight down (radians). */
const LEG_CONE = (50 * Math.PI) / 180;
/** A leg's end lies in the lowest part of the skeleton: below this fraction of its height from the top. */
const LEG_LEVEL = 0.6;

/**
 * Finds the head, arms and legs of any character from its skeleton's shape (image pixels, y down).
 *
 * Each end joint's limb runs from the end back to the nearest branch joint (or the root). Then:
 * - legs: ends below the root whose limb points down (within 50° of straight down) and that lie in the
 *   lowest 40 % of the skeleton's height (so arms hanging down at the sides stay arms);
 * - head: of the ends above the root whose limb points up, the most central (the smallest horizontal
 *   distance from the root), not the topmost: a character with raised hands (char4) has its hands
 *   higher than its head;
 * - arms: of the remaining ends, on each side of the root the one reaching farthest sideways;
 * - other: everything else (tails, ears, pigtails).
 * A character may lack any role (a blob has no arms, a snake no legs): it is listed in `missing`, and
 * motions substitute (wave with no arm sways the body instead) and say so.
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param hierarchy From `buildBoneHierarchy` on it.
 * @returns The limbs by role.
 * @example const roles = findLimbRoles(rig.skeleton, buildBoneHierarchy(rig.skeleton)); roles.arms.length
 */
export function findLimbRoles(skeleton: Skeleton, hierarchy: BoneHierarchy): LimbRoles {
  const { joints } = skeleton;
  const root = hierarchy.root;
  const rx = joints[2 * root];
  const ry = joints[2 * root + 1];
  const limbs = endLimbs(skeleton, hierarchy);
  let top = Infinity;
  let bottom = -Infinity;
  for (let j = 0; j < joints.length >> 1; j++) {
    top = Math.min(top, joints[2 * j + 1]);
    bottom = Math.max(bottom, joints[2 * j + 1]);
  }
  const legLevel = top + LEG_LEVEL * (bottom - top);
  const tipX = (l: Limb) => joints[2 * l.end];
  const tipY = (l: Limb) => joints[2 * l.end + 1];
  const legs = limbs.filter((l) => tipY(l) > ry && tipY(l) >= legLevel && Math.abs(l.direction - Math.PI / 2) <= LEG_CONE);
  const rest = limbs.filter((l) => !legs.includes(l));
  const upward = rest.filter((l) => tipY(l) < ry && Math.sin(l.direction) < 0 && -Math.sin(l.direction) >= 0.5 * Math.abs(Math.cos(l.direction)));
  upward.sort((a, b) => Math.abs(tipX(a) - rx) - Math.abs(tipX(b) - rx) || tipY(a) - tipY(b));
  const head = upward[0] ?? null;
  const arms: Limb[] = [];
  for (const side of ['left', 'right'] as const) {
    const candidates = rest.filter((l) => l !== head && l.side === side && Math.abs(tipX(l) - rx) > 0);
    candidates.sort((a, b) => Math.abs(tipX(b) - rx) - Math.abs(tipX(a) - rx));
    if (candidates.length > 0) arms.push(candidates[0]);
  }
  legs.sort((a, b) => tipX(a) - tipX(b));
  const other = rest.filter((l) => l !== head && !arms.includes(l));
  const missing: LimbRole[] = [];
  if (!head) missing.push('head');
  if (arms.length === 0) missing.push('arms');
  if (legs.length === 0) missing.push('legs');
  return { root, head, arms, legs, other, missing };
}

/** One limb per end joint (the root itself excluded). */
function endLimbs(skeleton: Skeleton, hierarchy: BoneHierarchy): Limb[] {
  const { joints, jointKinds } = skeleton;
  const root = hierarchy.root;
  const out: Limb[] = [];
  for (let end = 0; end < jointKinds.length; end++) {
    if (jointKinds[end] !== JointKind.end || end === root || hierarchy.jointBone[end] < 0) continue;
    const bones: number[] = [];
    let j = end;
    do {
      bones.push(hierarchy.jointBone[j]);
      j = hierarchy.jointParent[j];
    } while (j !== root && j >= 0 && jointKinds[j] !== JointKind.branch);
    bones.reverse();
    const dx = joints[2 * end] - joints[2 * j];
    const dy = joints[2 * end + 1] - joints[2 * j + 1];
    out.push({ end, base: j, bones, side: joints[2 * end] < joints[2 * root] ? 'left' : 'right', direction: Math.atan2(dy, dx) });
  }
  return out;
}
