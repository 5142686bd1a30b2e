import type { Rig } from '../pipeline/buildRig.ts';
import { solveIK } from '../ik/solveIK.ts';
import { poseSkeleton } from '../hierarchy/poseSkeleton.ts';
import { skinVertices } from '../skin/skinVertices.ts';
import { HoneError } from '../errors.ts';
import { JointKind } from '../types.ts';
import type { Deformation } from './prepareDeformation.ts';
import type { SmoothPose } from './turnPartSmoothly.ts';

/**
 * Inverse kinematics on a rig: the limb end nearest (x, y) is dragged to (targetX, targetY); the chain back
 * to the nearest branch point follows (CCD, see `solveIK`) and the refined mesh is skinned to the pose.
 * All coordinates in image pixels.
 * @param limits Optional joint limits, 2 per bone (min, max local angle in radians).
 * @returns The smooth pose, the dragged end joint and the remaining distance to the target in pixels.
 * @throws HoneError `BAD_COORDINATES` for non-finite points; `NO_SKELETON` for a skeleton without end joints.
 */
export function dragLimbEnd(
  rig: Rig,
  deformation: Deformation,
  x: number,
  y: number,
  targetX: number,
  targetY: number,
  limits?: Float64Array,
): SmoothPose & { endJoint: number; error: number } {
  if (![x, y, targetX, targetY].every(Number.isFinite)) throw new HoneError('BAD_COORDINATES', 'IK needs finite points');
  const { joints, jointKinds } = rig.skeleton;
  let endJoint = -1;
  let best = Infinity;
  for (let j = 0; j < jointKinds.length; j++) {
    if (jointKinds[j] !== JointKind.end) continue;
    const distance = Math.hypot(joints[2 * j] - x, joints[2 * j + 1] - y);
    if (distance < best) {
      best = distance;
      endJoint = j;
    }
  }
  if (endJoint < 0) throw new HoneError('NO_SKELETON', 'the skeleton has no limb end to drag');
  const { hierarchy } = deformation;
  const rest = { angles: new Float64Array(hierarchy.boneHead.length) };
  const solved = solveIK(hierarchy, joints, rest, endJoint, targetX, targetY, { limits });
  const posed = poseSkeleton(hierarchy, joints, solved.pose);
  const vertices = skinVertices(deformation.mesh.vertices, deformation.weights, posed.transforms);
  return { vertices, joints: posed.joints, angles: Float64Array.from(solved.pose.angles), endJoint, error: solved.error };
}
