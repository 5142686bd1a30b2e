import { JointKind } from '../types.ts';
import type { Animation } from '../animate/Animation.ts';
import type { Puppet } from '../animate/buildPuppet.ts';
import { frameTimes } from '../animate/frameTimes.ts';
import { poseAnimation } from '../animate/poseAnimation.ts';
import { nearestVertex } from '../math/nearestVertex.ts';

/**
 * How far a smooth puppet's limb ends lag behind their bones over an animation: for each end joint (a hand, a
 * foot, the head), the mesh vertex nearest it at rest should move rigidly with the joint's bone; the lag is the
 * largest distance, over the frames and the ends, between where it is posed and where that bone's transform
 * takes it.
 *
 * Smooth skinning blends each turn over a band about the joint; where the band is long (a pivot deep in the
 * body), the limb takes only part of its bone's turn, and a wave barely lifts the hand. Rigid parts never lag
 * (their lag is 0 up to the vertex's distance to the joint), so exports compare this to a tolerance.
 * @param puppet From `buildPuppet` (any deformation).
 * @param animation Over the puppet's bones.
 * @returns The largest lag in image pixels (0 when the skeleton has no end joint).
 * @throws HoneError `BAD_ARGUMENT` (from `poseAnimation`) when the animation's bone count is not the puppet's.
 * @example skinLag(buildPuppet(rig, { deformation: 'smooth' }), createMotion(rig, 'wave').animation) // px
 */
export function skinLag(puppet: Puppet, animation: Animation): number {
  const { joints, jointKinds, bones } = puppet.skeleton;
  const rest = puppet.mesh.vertices;
  const endBones: number[] = [];
  const nearest: number[] = [];
  for (let k = 0; k < bones.length >> 1; k++) {
    // The bone of each end joint (an end has exactly one bone).
    for (const j of [bones[2 * k], bones[2 * k + 1]]) {
      if (jointKinds[j] !== JointKind.end) continue;
      endBones.push(k);
      nearest.push(nearestVertex(rest, joints[2 * j], joints[2 * j + 1]));
    }
  }
  let lag = 0;
  for (const t of endBones.length > 0 ? frameTimes(animation) : []) {
    const { vertices, transforms: m } = poseAnimation(puppet, animation, t);
    for (let e = 0; e < endBones.length; e++) {
      const [k, v] = [endBones[e], nearest[e]];
      const [x, y] = [rest[2 * v], rest[2 * v + 1]];
      const dx = vertices[2 * v] - (m[6 * k] * x + m[6 * k + 2] * y + m[6 * k + 4]);
      const dy = vertices[2 * v + 1] - (m[6 * k + 1] * x + m[6 * k + 3] * y + m[6 * k + 5]);
      lag = Math.max(lag, Math.hypot(dx, dy));
    }
  }
  return lag;
}
