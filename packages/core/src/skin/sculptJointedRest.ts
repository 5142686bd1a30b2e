import type { BoneTransforms } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { JointedSkin } from './precomputeJointedSkin.ts';
import { solveJointedSeams } from './poseJointedSkin.ts';

/**
 * The sculpted rest that `poseJointedSkin(skin, transforms, out, rest)` maps exactly onto `shape`: per vertex,
 * rest + A⁻¹ (shape − solved), with solved the seams' ARAP solve (`solveJointedSeams`: what `poseJointedSkin`
 * adds the sculpt to, before it untangles) and A the linear part of the vertex's part transform. So an ARAP edit made in a pose is kept, and later bone turns carry it with its parts.
 * @param skin From `precomputeJointedSkin`.
 * @param transforms The pose the shape was made in: per bone, then the root, 6 numbers each (`poseSkeleton`).
 * @param shape The wanted posed shape `[x0, y0, ...]`, image pixels, one point per mesh vertex.
 * @returns The sculpted rest, same layout. A vertex whose part transform is singular keeps its rest point.
 * @throws HoneError `BAD_ARGUMENT` when `shape` does not hold one point per mesh vertex (and as `solveJointedSeams`).
 * @example const rest = sculptJointedRest(skin, transforms, edit.shape); poseJointedSkin(skin, transforms, undefined, rest) // = edit.shape
 */
export function sculptJointedRest(skin: JointedSkin, transforms: BoneTransforms, shape: Float64Array): Float64Array {
  const rest = skin.arap.rest;
  if (shape.length !== rest.length) throw new HoneError('BAD_ARGUMENT', `shape holds ${shape.length / 2} points, the mesh ${rest.length / 2}`);
  const posed = solveJointedSeams(skin, transforms);
  const out = Float64Array.from(rest);
  for (let v = 0; v < skin.labels.length; v++) {
    const m = 6 * (skin.labels[v] >= 0 ? skin.labels[v] : skin.boneCount);
    const [a, b, c, d] = [transforms[m], transforms[m + 1], transforms[m + 2], transforms[m + 3]];
    const det = a * d - b * c;
    if (!(Math.abs(det) > 1e-12)) continue;
    // (ex, ey) = A (dx, dy) with A = [a c; b d].
    const ex = shape[2 * v] - posed[2 * v];
    const ey = shape[2 * v + 1] - posed[2 * v + 1];
    out[2 * v] += (d * ex - c * ey) / det;
    out[2 * v + 1] += (-b * ex + a * ey) / det;
  }
  return out;
}
