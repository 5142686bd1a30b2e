import type { Skeleton, TriMesh } from '../types.ts';
import type { Animation } from '../animate/Animation.ts';
import { buildPuppet, type Puppet, type PuppetOptions } from '../animate/buildPuppet.ts';
import { foldedTriangles } from './foldedTriangles.ts';
import { posedFrames, type PosedFrames } from './posedFrames.ts';

/** The puppet an export uses and its posed frames. */
export interface ChosenDeformation {
  readonly puppet: Puppet;
  readonly frames: PosedFrames;
  /** Folded or crushed triangles of the smooth puppet summed over all frames (0 when it was clean or not tried). */
  readonly smoothFolds: number;
  /** Why the rigid deformation was used, when it was; undefined when smooth. */
  readonly reason?: string;
}

/**
 * Poses an animation with smooth skinning when it stays clean, else with the paper's rigid parts.
 *
 * Linear blend skinning collapses a limb turned far past ±90° (a forearm raised to wave); rigid parts
 * never fold (their hinge stretches instead). So the smooth puppet is tried first and kept only when no
 * triangle of any frame folds or shrinks below a fifth of its area (`foldedTriangles`).
 * @param rig The contour CDT and skeleton (e.g. a `Rig`).
 * @param animation Over the skeleton's bones (as `createMotion` makes it from `buildBoneHierarchy(rig.skeleton)`).
 * @param options `deformation: 'rigid'` skips the smooth try; `'smooth'` keeps smooth whatever folds.
 * @returns The puppet, its posed frames and, when rigid, why.
 * @example const { puppet, frames, reason } = chooseDeformation(rig, motion.animation)
 */
export function chooseDeformation(rig: { readonly mesh: TriMesh; readonly skeleton: Skeleton }, animation: Animation, options: PuppetOptions = {}): ChosenDeformation {
  if (options.deformation !== 'rigid') {
    const smooth = buildPuppet(rig, { ...options, deformation: 'smooth' });
    const frames = posedFrames(smooth, animation);
    if (smooth.deformation === 'smooth') {
      let folds = 0;
      for (const v of frames.vertices) folds += foldedTriangles(smooth.mesh, v);
      if (folds === 0 || options.deformation === 'smooth') return { puppet: smooth, frames, smoothFolds: folds };
      const rigid = buildPuppet(rig, { ...options, deformation: 'rigid' });
      return { puppet: rigid, frames: posedFrames(rigid, animation), smoothFolds: folds, reason: `smooth skinning folds ${folds} triangles over the frames: rigid parts used` };
    }
    return { puppet: smooth, frames, smoothFolds: 0, reason: 'the deformation mesh could not be built: rigid parts used' };
  }
  const rigid = buildPuppet(rig, options);
  return { puppet: rigid, frames: posedFrames(rigid, animation), smoothFolds: 0, reason: 'rigid deformation asked for' };
}
