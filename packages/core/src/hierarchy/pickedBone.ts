import type { PickedPart } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from './buildBoneHierarchy.ts';

/** Which bone of a hierarchy a pick turns, and whether it turns about its tail instead of its head. */
export interface PickedBone {
  /** The bone id (the pick's bone). */
  readonly bone: number;
  /**
   * False in the usual case: the pick's pivot is the bone's head (nearer the root), so the bone and its
   * children turn. True when the pivot is the bone's tail: the click was on the root's side of the bone, so
   * by the paper's rule the part that moves is everything on the tip's side, that is the rest of the figure,
   * while the pivot's own subtree stays (see `turnPickedPart`).
   */
  readonly reversed: boolean;
}

/**
 * Maps the paper's pick (pivot and tip joints of a bone) onto the bone hierarchy.
 * @param hierarchy From `buildBoneHierarchy`, built on the skeleton the pick was made on.
 * @param part From `pickPart`.
 * @returns The bone and whether it turns reversed (about its tail).
 * @throws HoneError `BAD_ARGUMENT` when the pick's joints are not the two ends of its bone in this hierarchy.
 * @example const { bone, reversed } = pickedBone(h, pickPart(rig.skeleton, rig.mesh, x, y));
 */
export function pickedBone(hierarchy: BoneHierarchy, part: PickedPart): PickedBone {
  const { bone, pivotJoint, tipJoint } = part;
  const head = hierarchy.boneHead[bone];
  const tail = hierarchy.boneTail[bone];
  if (!(bone >= 0 && bone < hierarchy.boneHead.length) || !((head === pivotJoint && tail === tipJoint) || (head === tipJoint && tail === pivotJoint))) {
    throw new HoneError('BAD_ARGUMENT', `pick of bone ${bone} (pivot ${pivotJoint}, tip ${tipJoint}) does not match the hierarchy`);
  }
  return { bone, reversed: pivotJoint !== head };
}
