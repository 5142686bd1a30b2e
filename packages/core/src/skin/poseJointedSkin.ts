import type { BoneTransforms } from '../types.ts';
import { HoneError } from '../errors.ts';
import { solveArap } from '../arap/solveArap.ts';
import type { JointedSkin } from './precomputeJointedSkin.ts';

/**
 * Poses a jointed skin: each pinned vertex goes where its bone's transform takes its rest position, and the seam
 * bands are solved by ARAP between them (`solveArap`). At rest it returns the rest shape exactly.
 * @param skin From `precomputeJointedSkin`.
 * @param transforms Per bone, then the root, 6 numbers in canvas `setTransform` layout (from `poseSkeleton`).
 * @param out Optional result of the mesh's vertex length (no allocation of it when given).
 * @returns Posed vertices `[x0, y0, ...]`, image pixels.
 * @throws HoneError `BAD_ARGUMENT` when `transforms` is too short for the pins' transforms, or `out` has the wrong length.
 * @example const posed = poseJointedSkin(skin, poseSkeleton(h, rig.skeleton.joints, pose).transforms)
 */
export function poseJointedSkin(skin: JointedSkin, transforms: BoneTransforms, out?: Float64Array): Float64Array {
  const { pins, pinTransforms } = skin;
  const rest = skin.arap.rest;
  const targets = new Float64Array(2 * pins.length);
  for (let i = 0; i < pins.length; i++) {
    const m = 6 * pinTransforms[i];
    if (m + 6 > transforms.length) throw new HoneError('BAD_ARGUMENT', `pin ${i} follows transform ${pinTransforms[i]}, only ${transforms.length / 6} given`);
    const x = rest[2 * pins[i]];
    const y = rest[2 * pins[i] + 1];
    targets[2 * i] = transforms[m] * x + transforms[m + 2] * y + transforms[m + 4];
    targets[2 * i + 1] = transforms[m + 1] * x + transforms[m + 3] * y + transforms[m + 5];
  }
  return solveArap(skin.arap, targets, out);
}
