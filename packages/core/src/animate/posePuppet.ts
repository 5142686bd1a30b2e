import type { SkeletonPose } from '../hierarchy/poseSkeleton.ts';
import { poseSkeleton } from '../hierarchy/poseSkeleton.ts';
import { skinVertices } from '../skin/skinVertices.ts';
import { poseJointedSkin } from '../skin/poseJointedSkin.ts';
import type { Puppet } from './buildPuppet.ts';

/** A posed puppet. */
export interface PosedPuppet {
  /** Posed mesh vertices `[x0, y0, ...]`, image pixels, same ids as `puppet.mesh.vertices`. */
  readonly vertices: Float64Array;
  /** Posed joints `[x0, y0, ...]`, image pixels. */
  readonly joints: Float64Array;
  /** Per bone (then the root) the rest → posed affine (`BoneTransforms` layout). */
  readonly transforms: Float64Array;
}

/**
 * Poses a puppet by bone angles: forward kinematics down the hierarchy, then linear blend skinning.
 * IK and pin targets in a `Pose` are not applied here (an IK or ARAP solver turns them into angles first).
 * @param puppet From `buildPuppet`.
 * @param pose Local angle per bone (radians, positive = clockwise on screen) and the whole figure's affine.
 * @returns Posed vertices, joints and transforms.
 * @throws HoneError `BAD_ARGUMENT` when the pose's angle count is not the puppet's bone count.
 * @example posePuppet(puppet, sampleAnimation(animation, t)).vertices
 */
export function posePuppet(puppet: Puppet, pose: SkeletonPose): PosedPuppet {
  const posed = poseSkeleton(puppet.hierarchy, puppet.skeleton.joints, pose);
  const vertices = puppet.jointed ? poseJointedSkin(puppet.jointed, posed.transforms) : skinVertices(puppet.mesh.vertices, puppet.weights, posed.transforms);
  return { vertices, joints: posed.joints, transforms: posed.transforms };
}
