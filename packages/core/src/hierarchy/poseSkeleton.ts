import type { BoneTransforms } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from './buildBoneHierarchy.ts';

/** A pose of a bone hierarchy: what forward kinematics reads. */
export interface SkeletonPose {
  /**
   * Per bone, its local rotation in radians relative to its parent (0 = as at rest), positive = clockwise on
   * screen (y down), about the bone's head joint.
   */
  readonly angles: Float64Array;
  /**
   * Optional transform of the whole figure, applied after the bones' rotations (6 numbers, canvas
   * `setTransform` layout as `BoneTransforms`): identity when absent.
   */
  readonly root?: Float64Array;
}

/** The result of forward kinematics. */
export interface PosedSkeleton {
  /** Posed joint positions `[x0, y0, ...]`, image pixels. */
  readonly joints: Float64Array;
  /**
   * Per bone, the rigid map from rest to posed image pixels (`BoneTransforms` layout, 6 per bone), then at
   * index `boneCount` one more: the root's (the whole-figure transform), which skinning uses for the part of
   * the body at the root that belongs to no bone.
   */
  readonly transforms: BoneTransforms;
}

/**
 * Forward kinematics: composes each bone's local rotation about its head joint down the chain from the root,
 * so that turning the upper arm carries the forearm and the hand.
 *
 * Bone k's transform is `root ∘ T(parent(k)) ∘ R(head_k, angle_k)`, where R(c, θ) turns about the rest
 * point c by θ: in y-down pixels x' = c + [cos −sin; sin cos](x − c), so +π/2 takes a point right of c to
 * below it. Posed joints are their bone's transform (`jointBone`, so never a loop's cut bone) applied to their
 * rest position (the root: `root` alone).
 * @param hierarchy From `buildBoneHierarchy`.
 * @param restJoints Rest joint positions `[x0, y0, ...]` (the skeleton's `joints`), image pixels.
 * @param pose Local angles per bone (radians) and an optional whole-figure transform.
 * @param out Optional result to fill in place (no allocation): `joints` of `restJoints.length`, `transforms`
 *   of `6 × (boneCount + 1)`.
 * @returns The posed joints and bone transforms (`out` when given).
 * @throws HoneError `BAD_ARGUMENT` when array lengths do not match the hierarchy.
 * @example const { transforms } = poseSkeleton(h, rig.skeleton.joints, { angles });
 */
export function poseSkeleton(hierarchy: BoneHierarchy, restJoints: Float64Array, pose: SkeletonPose, out?: PosedSkeleton): PosedSkeleton {
  const boneCount = hierarchy.boneHead.length;
  const { angles } = pose;
  const root = pose.root ?? IDENTITY;
  if (angles.length !== boneCount || restJoints.length !== 2 * hierarchy.jointParent.length || root.length !== 6) {
    throw new HoneError('BAD_ARGUMENT', `pose has ${angles.length} angles for ${boneCount} bones and ${restJoints.length / 2} joints for ${hierarchy.jointParent.length}`);
  }
  const joints = out?.joints ?? new Float64Array(restJoints.length);
  const transforms = out?.transforms ?? new Float64Array(6 * (boneCount + 1));
  if (joints.length !== restJoints.length || transforms.length !== 6 * (boneCount + 1)) {
    throw new HoneError('BAD_ARGUMENT', 'the output arrays do not match the hierarchy');
  }
  const { order, boneHead, boneTail, boneParent } = hierarchy;
  for (let i = 0; i < order.length; i++) {
    const k = order[i];
    const parent = boneParent[k];
    const source = parent < 0 ? root : transforms;
    const s = parent < 0 ? 0 : 6 * parent;
    composeRotation(source, s, restJoints[2 * boneHead[k]], restJoints[2 * boneHead[k] + 1], angles[k], transforms, 6 * k);
  }
  transforms.set(root, 6 * boneCount);
  // The root, and any joint in no bone, moves with the whole figure only.
  for (let j = 0; j < restJoints.length >> 1; j++) applyAt(root, 0, restJoints, j, joints);
  // A loop's cut bone is not its tail's link (the tail follows its own chain).
  const { jointBone } = hierarchy;
  for (let k = 0; k < boneCount; k++) if (jointBone[boneTail[k]] === k) applyAt(transforms, 6 * k, restJoints, boneTail[k], joints);
  return { joints, transforms };
}

const IDENTITY = new Float64Array([1, 0, 0, 1, 0, 0]);

/** Writes P ∘ R(c, θ) into out[o..o+5], where P is the affine at p[s..s+5]. */
function composeRotation(p: Float64Array, s: number, cx: number, cy: number, angle: number, out: Float64Array, o: number): void {
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  // R(c, θ): x ↦ M x + t with M = [cos −sin; sin cos], t = c − M c.
  const tx = cx - (cos * cx - sin * cy);
  const ty = cy - (sin * cx + cos * cy);
  const a = p[s];
  const b = p[s + 1];
  const c = p[s + 2];
  const d = p[s + 3];
  out[o] = a * cos + c * sin;
  out[o + 1] = b * cos + d * sin;
  out[o + 2] = -a * sin + c * cos;
  out[o + 3] = -b * sin + d * cos;
  out[o + 4] = a * tx + c * ty + p[s + 4];
  out[o + 5] = b * tx + d * ty + p[s + 5];
}

/** Applies the affine at m[s..s+5] to rest joint j, writing posed joint j. */
function applyAt(m: Float64Array, s: number, rest: Float64Array, j: number, out: Float64Array): void {
  const x = rest[2 * j];
  const y = rest[2 * j + 1];
  out[2 * j] = m[s] * x + m[s + 2] * y + m[s + 4];
  out[2 * j + 1] = m[s + 1] * x + m[s + 3] * y + m[s + 5];
}
