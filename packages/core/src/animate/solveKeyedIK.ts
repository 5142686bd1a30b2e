import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { solveIK } from '../ik/solveIK.ts';
import type { Pose } from './Animation.ts';

/**
 * Applies a sampled pose's IK targets: each target's limb chain (end joint = the target's `id`) is re-solved by
 * CCD (`solveIK`) from the pose's keyed angles towards the target, one limb after another in the targets' order.
 *
 * Why from the keyed angles: keys set in the editor hold the IK-solved angles too, so between two keys the
 * interpolated angles start the solver near the answer, and the limb bends continuously from frame to frame.
 * A target whose id is not a joint below the root is skipped (an animation keyed on another skeleton).
 * @param hierarchy From `buildBoneHierarchy`.
 * @param restJoints Rest joints `[x0, y0, ...]`, image pixels (origin top-left, y down).
 * @param pose From `sampleAnimation`: angles per bone (radians, clockwise on screen), root, IK targets (image pixels).
 * @param limits Optional joint limits, 2 per bone `[min0, max0, ...]` radians (NaN: none), as `solveIK` takes them.
 * @returns New angles, one per bone (the pose's own when it has no IK target).
 * @throws HoneError `BAD_ARGUMENT` from `solveIK` for a limits array of the wrong length.
 * @example const angles = solveKeyedIK(h, rig.skeleton.joints, sampleAnimation(animation, t), limits)
 */
export function solveKeyedIK(hierarchy: BoneHierarchy, restJoints: Float64Array, pose: Pose, limits?: Float64Array): Float64Array {
  let angles = Float64Array.from(pose.angles);
  const joints = hierarchy.jointParent.length;
  for (const target of pose.ikTargets) {
    const j = target.id;
    if (!(Number.isInteger(j) && j >= 0 && j < joints) || hierarchy.jointBone[j] < 0) continue;
    const current = { angles, root: pose.root };
    angles = Float64Array.from(solveIK(hierarchy, restJoints, current, j, target.x, target.y, { limits }).pose.angles);
  }
  return angles;
}
