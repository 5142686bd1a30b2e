import { poseSkeleton } from '../hierarchy/poseSkeleton.ts';
import { skinVertices } from '../skin/skinVertices.ts';
import { poseJointedSkin } from '../skin/poseJointedSkin.ts';
import type { Animation } from './Animation.ts';
import type { Puppet } from './buildPuppet.ts';
import type { PosedPuppet } from './posePuppet.ts';
import type { KeyedPins } from './prepareKeyedPins.ts';
import { sampleAnimation } from './sampleAnimation.ts';
import { sculptKeyedPins } from './sculptKeyedPins.ts';
import { solveKeyedIK } from './solveKeyedIK.ts';

/**
 * Poses a puppet at a time of an animation with everything keyed applied: rotations (short way round), the
 * figure's turn and offset, IK targets (chains re-solved within `puppet.limits`, `solveKeyedIK`) and ARAP pins
 * (the rest re-sculpted so the pins land on their targets, `sculptKeyedPins`), then skinned.
 * @param puppet From `buildPuppet`.
 * @param animation Over the puppet's bones.
 * @param time Seconds (wraps or clamps as `sampleAnimation`).
 * @param pins `prepareKeyedPins(puppet.mesh, animation)`, made once for all frames; null or absent: pins ignored.
 * @returns Posed vertices (of `puppet.mesh`), joints and transforms, image pixels.
 * @throws HoneError `BAD_ARGUMENT` when the animation's bone count is not the puppet's.
 * @example const pins = prepareKeyedPins(puppet.mesh, a); const frame = poseAnimation(puppet, a, 0.5, pins)
 */
export function poseAnimation(puppet: Puppet, animation: Animation, time: number, pins?: KeyedPins | null): PosedPuppet {
  const sampled = sampleAnimation(animation, time);
  const angles = sampled.ikTargets.length > 0 ? solveKeyedIK(puppet.hierarchy, puppet.skeleton.joints, sampled, puppet.limits) : sampled.angles;
  const posed = poseSkeleton(puppet.hierarchy, puppet.skeleton.joints, { angles, root: sampled.root });
  const rest = pins ? sculptKeyedPins(pins, sampled.pins, puppet.weights, posed.transforms) : puppet.mesh.vertices;
  // A jointed puppet solves its seams and carries the pins' sculpt (made against its part weights) with its parts.
  const vertices = puppet.jointed ? poseJointedSkin(puppet.jointed, posed.transforms, undefined, pins ? rest : undefined) : skinVertices(rest, puppet.weights, posed.transforms);
  return { vertices, joints: posed.joints, transforms: posed.transforms };
}
