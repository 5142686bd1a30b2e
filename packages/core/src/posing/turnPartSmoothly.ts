import type { Rig } from '../pipeline/buildRig.ts';
import { pickPart } from '../pick/pickPart.ts';
import { turnPickedPart } from '../hierarchy/turnPickedPart.ts';
import { poseSkeleton } from '../hierarchy/poseSkeleton.ts';
import { skinVertices } from '../skin/skinVertices.ts';
import type { PickedPart } from '../types.ts';
import type { Deformation } from './prepareDeformation.ts';
import type { JointedSkin } from '../skin/precomputeJointedSkin.ts';
import { poseJointedSkin } from '../skin/poseJointedSkin.ts';

/** A smooth pose of the refined mesh and what produced it. */
export interface SmoothPose {
  /** Deformed vertices of `deformation.mesh`, `[x0, y0, ...]`, image pixels. */
  readonly vertices: Float64Array;
  /** Posed joints, `[x0, y0, ...]`, image pixels. */
  readonly joints: Float64Array;
  /** Local bone angles, radians (positive = clockwise on screen). */
  readonly angles: Float64Array;
}

/**
 * Forward kinematics with smooth joints: the part a click at (x, y) picks (the paper's rule) turns by
 * `angle` about its pivot, carrying the bones that hang from it, and the refined mesh follows by
 * linear blend skinning, or, given a jointed skin, with each part following its bone exactly and the seams
 * solved by ARAP (`poseJointedSkin`).
 * @param jointed Optional: `precomputeJointedSkin` of `deformation` (same mesh and hierarchy).
 * @param x Click x in image pixels. @param y Click y in image pixels.
 * @param angle Radians, positive = clockwise on screen.
 * @returns The deformed refined mesh, the posed joints, the angles, and the pick.
 * @throws HoneError `NO_SKELETON`, `BAD_COORDINATES`.
 */
export function turnPartSmoothly(rig: Rig, deformation: Deformation, x: number, y: number, angle: number, jointed?: JointedSkin): SmoothPose & { part: PickedPart } {
  const part = pickPart(rig.skeleton, rig.mesh, x, y);
  const { hierarchy } = deformation;
  const rest = { angles: new Float64Array(hierarchy.boneHead.length) };
  const pose = turnPickedPart(hierarchy, rig.skeleton.joints, rest, part, angle);
  const posed = poseSkeleton(hierarchy, rig.skeleton.joints, pose);
  const vertices = jointed ? poseJointedSkin(jointed, posed.transforms) : skinVertices(deformation.mesh.vertices, deformation.weights, posed.transforms);
  return { vertices, joints: posed.joints, angles: Float64Array.from(pose.angles), part };
}
