import type { ClassifiedMesh, PickedPart, Skeleton } from '../types.ts';
import { JointKind } from '../types.ts';
import { jointRegion } from './jointRegion.ts';

/**
 * The part a click at (x, y) moves once its bone is chosen: the paper's steps 3 and 4 (PAPER.md §4, see
 * `pickPart`): pivot = the bone's end farther from the click (an exact tie: the end that is not an end joint,
 * else the bone's first joint), tip = the other, region = the triangles beyond the pivot's triangle toward the tip (`jointRegion`).
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param mesh The contour-only classified CDT the skeleton was built on.
 * @param bone The chosen bone id.
 * @param x Click x in image pixels.
 * @param y Click y in image pixels.
 * @param fallback Whether the bone was chosen by the fallback rule (copied into the result).
 * @param cuts Loop cuts of a mesh with holes (`[a0, b0, ...]` chord vertex ids), as `partRegion` takes them.
 * @returns The bone, pivot and tip joints, the sorted region triangle ids, and `fallback`.
 * @example const part = pickBonePart(rig.skeleton, rig.mesh, 3, 120, 85, false);
 */
export function pickBonePart(
  skeleton: Skeleton,
  mesh: ClassifiedMesh,
  bone: number,
  x: number,
  y: number,
  fallback: boolean,
  cuts?: Uint32Array,
): PickedPart {
  const { bones, joints, jointKinds } = skeleton;
  const a = bones[2 * bone];
  const b = bones[2 * bone + 1];
  const da = Math.hypot(joints[2 * a] - x, joints[2 * a + 1] - y);
  const db = Math.hypot(joints[2 * b] - x, joints[2 * b + 1] - y);
  let pivotJoint = da >= db ? a : b;
  if (da === db && jointKinds[a] === JointKind.end && jointKinds[b] !== JointKind.end) pivotJoint = b;
  const tipJoint = pivotJoint === a ? b : a;
  const triangles = jointRegion(skeleton, mesh, pivotJoint, tipJoint, cuts);
  return { bone, pivotJoint, tipJoint, triangles, fallback };
}

