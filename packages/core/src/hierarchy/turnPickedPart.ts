import type { PickedPart } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from './buildBoneHierarchy.ts';
import { pickedBone } from './pickedBone.ts';
import { poseSkeleton, type SkeletonPose } from './poseSkeleton.ts';

/**
 * Turns the part a click picked by `angle` about its pivot, as one drag does: returns the new pose.
 *
 * - Pivot = the bone's head (the usual case, e.g. a click on the forearm near the hand): the bone's local
 *   angle grows by `angle`, so the bone and everything it carries turn about the pivot.
 * - Pivot = the bone's tail (a click on the root's side of the bone): the paper moves the tip's side, the
 *   rest of the figure. The hierarchy is re-rooted locally: the whole figure turns by `angle` about the
 *   pivot's posed position (the pose's `root` transform), and each bone hanging from the pivot turns back
 *   by `angle`, so the pivot's subtree stays exactly where it was.
 * Rotations: radians, positive = clockwise on screen (y down).
 * @param hierarchy From `buildBoneHierarchy`.
 * @param restJoints Rest joint positions `[x0, y0, ...]`, image pixels.
 * @param pose The current pose; not modified.
 * @param part From `pickPart` on the same skeleton.
 * @param angle Radians to turn by.
 * @returns A new pose.
 * @throws HoneError `BAD_ARGUMENT` for a non-finite angle or a pick that does not match the hierarchy.
 * @example pose = turnPickedPart(h, rig.skeleton.joints, pose, part, Math.PI / 4);
 */
export function turnPickedPart(hierarchy: BoneHierarchy, restJoints: Float64Array, pose: SkeletonPose, part: PickedPart, angle: number): SkeletonPose {
  if (!Number.isFinite(angle)) throw new HoneError('BAD_ARGUMENT', `rotation angle ${angle} is not finite`);
  const { bone, reversed } = pickedBone(hierarchy, part);
  const angles = Float64Array.from(pose.angles);
  if (!reversed) {
    angles[bone] += angle;
    return pose.root ? { angles, root: pose.root } : { angles };
  }
  const pivot = hierarchy.boneTail[bone];
  const posed = poseSkeleton(hierarchy, restJoints, pose).joints;
  const px = posed[2 * pivot];
  const py = posed[2 * pivot + 1];
  for (let k = 0; k < angles.length; k++) if (hierarchy.boneHead[k] === pivot) angles[k] -= angle;
  return { angles, root: turnAbout(pose.root ?? new Float64Array([1, 0, 0, 1, 0, 0]), px, py, angle) };
}

/** R(p, θ) ∘ m: the affine m followed by a turn about (px, py). */
function turnAbout(m: Float64Array, px: number, py: number, angle: number): Float64Array {
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  const out = new Float64Array(6);
  out[0] = cos * m[0] - sin * m[1];
  out[1] = sin * m[0] + cos * m[1];
  out[2] = cos * m[2] - sin * m[3];
  out[3] = sin * m[2] + cos * m[3];
  const ex = m[4] - px;
  const ey = m[5] - py;
  out[4] = px + cos * ex - sin * ey;
  out[5] = py + sin * ex + cos * ey;
  return out;
}
