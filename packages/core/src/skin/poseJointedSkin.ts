import type { BoneTransforms } from '../types.ts';
import { HoneError } from '../errors.ts';
import { solveArap } from '../arap/solveArap.ts';
import { untangleTriangles } from './untangleTriangles.ts';
import { settleStillSeams } from './settleStillSeams.ts';
import type { JointedSkin } from './precomputeJointedSkin.ts';

/**
 * Poses a jointed skin: each pinned vertex goes where its bone's transform takes its rest position, and the seam
 * bands are solved by ARAP between them (`solveArap`), band vertices far from every seam that bends in the pose
 * go back with their parts (`settleStillSeams`), and band triangles folded are unfolded where moving band vertices
 * can (`untangleTriangles`; the pins never move, nor the band vertices settled onto their parts). At rest it returns the rest shape exactly.
 *
 * With `sculpted` (a rest shape an ARAP edit or keyed pins sculpted, see `sculptJointedRest`), each vertex also
 * carries its sculpt, p − rest, turned and scaled by its part's transform: the sculpt moves with the bones and
 * the seams still bend.
 * @param skin From `precomputeJointedSkin`.
 * @param transforms Per bone, then the root, 6 numbers in canvas `setTransform` layout (from `poseSkeleton`).
 * @param out Optional result of the mesh's vertex length (no allocation of it when given).
 * @param sculpted Optional sculpted rest `[x0, y0, ...]`, image pixels, same length as the mesh's vertices.
 * @returns Posed vertices `[x0, y0, ...]`, image pixels.
 * @throws HoneError `BAD_ARGUMENT` when `transforms` holds fewer than the skin's bones and root, or `out` or `sculpted` has the wrong length.
 * @example const posed = poseJointedSkin(skin, poseSkeleton(h, rig.skeleton.joints, pose).transforms)
 */
export function poseJointedSkin(skin: JointedSkin, transforms: BoneTransforms, out?: Float64Array, sculpted?: Float64Array): Float64Array {
  if (sculpted && sculpted.length !== skin.arap.rest.length) throw new HoneError('BAD_ARGUMENT', `sculpted rest holds ${sculpted.length / 2} points, the mesh ${skin.arap.rest.length / 2}`);
  const result = solveJointedSeams(skin, transforms, out);
  if (sculpted) carrySculpt(skin, transforms, sculpted, result);
  untangleTriangles(skin.untangling, result, skin.settled);
  return result;
}

/**
 * The ARAP step of `poseJointedSkin` alone: each pinned vertex where its bone's transform takes its rest position,
 * the seam bands solved between them and settled where no seam near them bends (`settleStillSeams`), before any
 * sculpt is carried or any fold untangled (what `sculptJointedRest` inverts against).
 * @param skin From `precomputeJointedSkin`.
 * @param transforms Per bone, then the root, 6 numbers each (`poseSkeleton`).
 * @param out Optional result of the mesh's vertex length.
 * @returns Solved vertices `[x0, y0, ...]`, image pixels.
 * @throws HoneError `BAD_ARGUMENT` when `transforms` holds fewer than the skin's bones and root, or `out` has the wrong length.
 * @example const solved = solveJointedSeams(skin, transforms)
 */
export function solveJointedSeams(skin: JointedSkin, transforms: BoneTransforms, out?: Float64Array): Float64Array {
  const { pins, labels, boneCount, targets } = skin;
  const rest = skin.arap.rest;
  if (transforms.length < 6 * (boneCount + 1)) throw new HoneError('BAD_ARGUMENT', `the skin follows ${boneCount + 1} transforms, only ${Math.floor(transforms.length / 6)} given`);
  for (let i = 0; i < pins.length; i++) {
    const m = 6 * (labels[pins[i]] >= 0 ? labels[pins[i]] : boneCount);
    const x = rest[2 * pins[i]];
    const y = rest[2 * pins[i] + 1];
    targets[2 * i] = transforms[m] * x + transforms[m + 2] * y + transforms[m + 4];
    targets[2 * i + 1] = transforms[m + 1] * x + transforms[m + 3] * y + transforms[m + 5];
  }
  const solved = solveArap(skin.arap, targets, out);
  settleStillSeams(skin.seams, labels, boneCount, rest, transforms, solved, skin.settled);
  return solved;
}

/** Adds to `result` each vertex's sculpt (sculpted − rest), turned and scaled by its part's transform. */
function carrySculpt(skin: JointedSkin, transforms: BoneTransforms, sculpted: Float64Array, result: Float64Array): void {
  const { labels, boneCount } = skin;
  const rest = skin.arap.rest;
  const transformOf = (v: number) => 6 * (labels[v] >= 0 ? labels[v] : boneCount);
  for (let v = 0; v < labels.length; v++) {
    const m = transformOf(v);
    const dx = sculpted[2 * v] - rest[2 * v];
    const dy = sculpted[2 * v + 1] - rest[2 * v + 1];
    result[2 * v] += transforms[m] * dx + transforms[m + 2] * dy;
    result[2 * v + 1] += transforms[m + 1] * dx + transforms[m + 3] * dy;
  }
}
