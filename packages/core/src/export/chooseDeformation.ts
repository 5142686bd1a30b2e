import type { Skeleton, TriMesh } from '../types.ts';
import type { Animation } from '../animate/Animation.ts';
import { buildPuppet, type Puppet, type PuppetOptions } from '../animate/buildPuppet.ts';
import { foldedTriangles } from './foldedTriangles.ts';
import { posedFrames, type PosedFrames } from './posedFrames.ts';
import { skinLag } from './skinLag.ts';
import { pointsBounds } from '../math/pointsBounds.ts';
import { estimateRefinedVertices } from '../refine/estimateRefinedVertices.ts';

/** Largest lag of a limb end behind its bone (`skinLag`) kept with smooth skinning, as a fraction of the character's size. */
const maxLagFraction = 0.03;

/**
 * The smooth try's deformation mesh, when the options name no density: twice as fine as `refineMesh`'s default
 * (density 2), up to about `smoothVertexBudget` vertices. Each blend band is the shortest whose linear triangles
 * fold nothing (`tuneBlendBands`); halving the triangles lets shorter bands pass, so more limbs follow their
 * bones: on the shared characters, tip regions taking at least half of a 90° turn go from 41 to 51 of 128 bones,
 * and the motion presets kept smooth from 16 to 22 of 64, all of them sprites (about 1,000 vertices at density 1,
 * 4,000 at 2). The drawings' bands are bounded by their seams, not by the triangles, and gain nothing: the budget
 * keeps their meshes, and the export's time, near the default (char1: 2,900 vertices at density 1).
 */
const smoothVertexBudget = 4500;

/** The density `chooseDeformation` refines the smooth try's mesh at (see `smoothVertexBudget`), in [1, 2]. */
function smoothDensity(cdt: TriMesh): number {
  const contour = cdt.vertices.length >> 1;
  const interior = estimateRefinedVertices(cdt, 1) - contour;
  if (!(interior > 0)) return 1;
  return Math.min(2, Math.max(1, Math.sqrt(Math.max(0, smoothVertexBudget - contour) / interior)));
}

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
 * Poses an animation with smooth skinning when it stays clean and follows the bones, else with the paper's
 * rigid parts.
 *
 * Smooth skinning blends turns by angle about the joints and is checked to fold no triangle with every bone
 * turned within ±90°, alone or all at once (`computeSkinWeights`); past that (a forearm raised far to wave)
 * its linear triangles can still fold, while rigid parts never fold (their hinge stretches instead). Where its
 * blend bands are long (a pivot deep in the body) a limb takes only part of its bone's turn and the motion
 * all but vanishes (a wave that does not lift the hand). So the smooth puppet is tried first and kept only
 * when no triangle of any frame folds or shrinks below a fifth of its area (`foldedTriangles`) and no limb end
 * lags its bone by more than 3 % of the character's size (`skinLag`). The smooth puppet's mesh is up to twice as
 * fine as `refineMesh`'s default unless `options.density` says otherwise (see `smoothVertexBudget`).
 * @param rig The contour CDT and skeleton (e.g. a `Rig`).
 * @param animation Over the skeleton's bones (as `createMotion` makes it from `buildBoneHierarchy(rig.skeleton)`).
 * @param options `deformation: 'rigid'` skips the smooth try; `'smooth'` keeps smooth whatever folds; `'jointed'` poses the
 *   jointed skin (`precomputeJointedSkin`) with no try.
 * @returns The puppet, its posed frames and, when rigid, why.
 * @example const { puppet, frames, reason } = chooseDeformation(rig, motion.animation)
 */
export function chooseDeformation(rig: { readonly mesh: TriMesh; readonly skeleton: Skeleton }, animation: Animation, options: PuppetOptions = {}): ChosenDeformation {
  if (options.deformation === 'jointed') {
    // Asked for: parts follow their bones by construction (no lag); a fold is left out as the editor does.
    const jointed = buildPuppet(rig, options);
    return { puppet: jointed, frames: posedFrames(jointed, animation), smoothFolds: 0, ...(jointed.deformation === 'jointed' ? {} : { reason: 'the deformation mesh could not be built: rigid parts used' }) };
  }
  if (options.deformation !== 'rigid') {
    const smooth = buildPuppet(rig, { ...options, deformation: 'smooth', density: options.density ?? smoothDensity(rig.mesh) });
    const frames = posedFrames(smooth, animation);
    if (smooth.deformation === 'smooth') {
      let folds = 0;
      for (const v of frames.vertices) folds += foldedTriangles(smooth.mesh, v);
      if (options.deformation === 'smooth') return { puppet: smooth, frames, smoothFolds: folds };
      const lag = folds === 0 ? skinLag(smooth, animation) : 0;
      const [minX, minY, maxX, maxY] = pointsBounds(rig.mesh.vertices);
      const tolerance = maxLagFraction * Math.max(maxX - minX, maxY - minY);
      if (folds === 0 && lag <= tolerance) return { puppet: smooth, frames, smoothFolds: folds };
      const rigid = buildPuppet(rig, { ...options, deformation: 'rigid' });
      const reason = folds > 0
        ? `smooth skinning folds ${folds} triangles over the frames: rigid parts used`
        : `smooth skinning lags a limb end ${lag.toFixed(0)} px behind its bone (over ${tolerance.toFixed(0)} px): rigid parts used`;
      return { puppet: rigid, frames: posedFrames(rigid, animation), smoothFolds: folds, reason };
    }
    return { puppet: smooth, frames, smoothFolds: 0, reason: 'the deformation mesh could not be built: rigid parts used' };
  }
  const rigid = buildPuppet(rig, options);
  return { puppet: rigid, frames: posedFrames(rigid, animation), smoothFolds: 0, reason: 'rigid deformation asked for' };
}
