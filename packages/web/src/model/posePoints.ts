import { poseSkeleton } from '../../../core/src/hierarchy/poseSkeleton.ts';
import { turnPickedPart } from '../../../core/src/hierarchy/turnPickedPart.ts';
import { skinVertices } from '../../../core/src/skin/skinVertices.ts';
import { poseJointedSkin } from '../../../core/src/skin/poseJointedSkin.ts';
import { sculptJointedRest } from '../../../core/src/skin/sculptJointedRest.ts';
import type { SkinWeights } from '../../../core/src/skin/computeSkinWeights.ts';
import type { Deformation } from './deformation.ts';
import type { PoseEdit, RigData } from './types.ts';

/**
 * The pose after a list of edits: local angles per bone (radians, clockwise on screen), the whole-figure
 * transform, and the rest shape the skinning reads (the deformation mesh's own vertices until an ARAP edit
 * sculpts it).
 */
export interface FoldedPose {
  readonly angles: Float64Array;
  readonly root?: Float64Array;
  /** Skinning rest `[x0, y0, ...]` per deformation vertex, image pixels. */
  readonly rest: Float64Array;
}

/** The rig's points after a pose, `[x0, y0, ...]` in image pixels. */
export interface PosedPoints {
  /** The contour CDT's vertices (the first vertices of the deformation mesh): what overlay and pick use. */
  readonly vertices: Float64Array;
  /** Skeleton joints (forward kinematics). */
  readonly joints: Float64Array;
  /** The deformation mesh's vertices: what the picture is drawn on. */
  readonly deformed: Float64Array;
  /** The figure's own transform (the root part's, 6 numbers as `poseSkeleton` gives); absent: the identity. */
  readonly root?: Float64Array;
}

/** The rest pose of a deformation. */
export function restPose(d: Deformation): FoldedPose {
  return { angles: new Float64Array(d.hierarchy.boneHead.length), rest: d.mesh.vertices };
}

/**
 * Replays pose edits over `from` (default: rest), in order:
 * - rotate: the picked bone turns about the pick's pivot, carrying its children (core's `turnPickedPart`);
 * - ik: the chain's local angles are set;
 * - arap: the absolute shape is kept by re-expressing it as a sculpted rest under the current skinning, so
 *   later FK/IK edits carry it along with the bones (an ARAP-bent arm turns with the shoulder).
 */
export function foldPose(rig: RigData, d: Deformation, weights: SkinWeights, edits: readonly PoseEdit[], from: FoldedPose = restPose(d)): FoldedPose {
  let pose = from;
  for (const edit of edits) pose = applyEdit(rig, d, weights, pose, edit);
  return pose;
}

function applyEdit(rig: RigData, d: Deformation, weights: SkinWeights, pose: FoldedPose, edit: PoseEdit): FoldedPose {
  const h = d.hierarchy;
  switch (edit.type) {
    case 'rotate': {
      const head = h.boneHead[edit.bone];
      const tail = h.boneTail[edit.bone];
      const tipJoint = edit.tipJoint ?? (edit.pivotJoint === head ? tail : head);
      const part = { bone: edit.bone, pivotJoint: edit.pivotJoint, tipJoint, triangles: edit.region, fallback: false };
      const next = turnPickedPart(h, rig.skeleton.joints, pose, part, edit.angle);
      return { ...next, rest: pose.rest };
    }
    case 'ik': {
      const angles = Float64Array.from(pose.angles);
      for (let i = 0; i < edit.bones.length; i++) angles[edit.bones[i]] = edit.angles[i];
      return { angles, root: pose.root, rest: pose.rest };
    }
    case 'setPose':
      if (edit.relative) return { angles: pose.angles.map((a, i) => a + (edit.angles[i] ?? 0)), root: pose.root, rest: pose.rest };
      return { angles: Float64Array.from(edit.angles), root: edit.root ? Float64Array.from(edit.root) : undefined, rest: pose.rest };
    case 'arap': {
      const transforms = poseSkeleton(h, rig.skeleton.joints, pose).transforms;
      const rest = weights === d.jointed && d.jointedSkin ? sculptJointedRest(d.jointedSkin, transforms, edit.shape) : sculptedRest(edit.shape, weights, transforms, pose.rest);
      return { angles: pose.angles, root: pose.root, rest };
    }
  }
}

/** Posed points of a folded pose; `out` (same sizes) is filled in place when given. */
export function posePoints(rig: RigData, d: Deformation, weights: SkinWeights, pose: FoldedPose, out?: PosedPoints): PosedPoints {
  const posed = poseSkeleton(d.hierarchy, rig.skeleton.joints, pose, out && { joints: out.joints, transforms: scratchTransforms(d) });
  // The jointed mode solves its seams (ARAP between the parts' pinned cores), carrying an ARAP edit's sculpt with the parts.
  const jointed = weights === d.jointed ? d.jointedSkin : null;
  const sculpted = pose.rest === d.mesh.vertices ? undefined : pose.rest;
  const deformed = jointed ? poseJointedSkin(jointed, posed.transforms, out?.deformed, sculpted) : skinVertices(pose.rest, weights, posed.transforms, out?.deformed);
  const r = 6 * d.hierarchy.boneHead.length;
  return { vertices: deformed.subarray(0, 2 * d.cdtVertexCount), joints: posed.joints, deformed, root: posed.transforms.slice(r, r + 6) };
}

const scratch = new WeakMap<Deformation, Float64Array>();
function scratchTransforms(d: Deformation): Float64Array {
  let t = scratch.get(d);
  if (!t) scratch.set(d, (t = new Float64Array(6 * (d.hierarchy.boneHead.length + 1))));
  return t;
}

/**
 * The rest positions that linear blend skinning maps onto `shape` under `transforms`: per vertex, the blended
 * affine (A, t) is inverted, rest' = A⁻¹ (shape − t). A vertex whose blend is singular keeps `fallback`.
 */
export function sculptedRest(shape: Float64Array, weights: SkinWeights, transforms: Float64Array, fallback: Float64Array): Float64Array {
  const out = new Float64Array(shape.length);
  const { bones, weights: w } = weights;
  for (let v = 0; v < shape.length >> 1; v++) {
    let a = 0, b = 0, c = 0, dd = 0, e = 0, f = 0;
    for (let s = 4 * v; s < 4 * v + 4; s++) {
      const k = 6 * bones[s];
      const ws = w[s];
      a += ws * transforms[k];
      b += ws * transforms[k + 1];
      c += ws * transforms[k + 2];
      dd += ws * transforms[k + 3];
      e += ws * transforms[k + 4];
      f += ws * transforms[k + 5];
    }
    const det = a * dd - b * c;
    if (!(Math.abs(det) > 1e-9)) {
      out[2 * v] = fallback[2 * v];
      out[2 * v + 1] = fallback[2 * v + 1];
      continue;
    }
    // (x, y) = A (rx, ry) + (e, f) with A = [a c; b d].
    const x = shape[2 * v] - e;
    const y = shape[2 * v + 1] - f;
    out[2 * v] = (dd * x - c * y) / det;
    out[2 * v + 1] = (-b * x + a * y) / det;
  }
  return out;
}
