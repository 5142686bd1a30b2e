import type { Skeleton, TriMesh } from '../types.ts';
import { buildBoneHierarchy, type BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { refineMesh, type RefineOptions } from '../refine/refineMesh.ts';
import { computeSkinWeights, type SkinWeights } from '../skin/computeSkinWeights.ts';
import { rigidSkinWeights } from './rigidSkinWeights.ts';
import { precomputeJointedSkin, type JointedSkin } from '../skin/precomputeJointedSkin.ts';
import { partWeights } from '../skin/partWeights.ts';
import { HoneError } from '../errors.ts';

/** Everything needed to pose a character by bone angles: the mesh that deforms and its skinning. */
export interface Puppet {
  readonly skeleton: Skeleton;
  readonly hierarchy: BoneHierarchy;
  /** The mesh that deforms, rest positions in image pixels: the refined deformation mesh, or the contour CDT. */
  readonly mesh: TriMesh;
  /** 4 (transform, weight) slots per mesh vertex; transform id `boneCount` is the root's (see `poseSkeleton`). */
  readonly weights: SkinWeights;
  /**
   * `smooth`: refined mesh with smooth weights (`refineMesh` + `computeSkinWeights`); `jointed`: refined mesh
   * posed by its jointed skin (see `jointed`); `rigid`: the contour CDT, each vertex wholly on the bone whose pick
   * region holds it (the paper's FK, a hinge stretches).
   */
  readonly deformation: 'smooth' | 'rigid' | 'jointed';
  /**
   * `jointed` only: the jointed skin (`precomputeJointedSkin`: part cores pinned to their bones, seams solved by
   * ARAP each frame); `weights` then hold each vertex on its part's bone (what glTF and keyed pins use).
   */
  readonly jointed?: JointedSkin;
  /** Joint limits for keyed IK targets, 2 per bone `[min0, max0, ...]` radians (NaN: none); absent: none. */
  readonly limits?: Float64Array;
}

/** Options of {@link buildPuppet}. */
export interface PuppetOptions {
  /** `smooth` (default), `jointed` or `rigid`; smooth and jointed fall back to rigid when refining or skinning fails. */
  readonly deformation?: 'smooth' | 'rigid' | 'jointed';
  /** Density of the refined mesh (see `RefineOptions.density`). */
  readonly density?: RefineOptions['density'];
  /** Root joint of the hierarchy (default: the most central branch point). */
  readonly root?: number;
  /** Joint limits the puppet's keyed IK targets are solved within (see `Puppet.limits`). */
  readonly limits?: Float64Array;
}

/**
 * Makes a posable puppet from a rig's CDT and skeleton: the adapter between the animation model (bone
 * angles) and whichever deformation is available.
 * @param rig The contour CDT (`mesh`, image pixels) and the skeleton built on it (e.g. a `Rig`).
 * @param options Deformation kind, mesh density, root joint.
 * @returns The puppet; `deformation` says which deformation it got.
 * @throws HoneError `NO_SKELETON` or `BAD_ARGUMENT` from `buildBoneHierarchy` (an empty or cyclic skeleton);
 *   `BAD_ARGUMENT` for limits that are not 2 per bone.
 * @example const puppet = buildPuppet(rig); posePuppet(puppet, sampleAnimation(animation, 0.5))
 */
export function buildPuppet(rig: { readonly mesh: TriMesh; readonly skeleton: Skeleton }, options: PuppetOptions = {}): Puppet {
  const hierarchy = buildBoneHierarchy(rig.skeleton, options.root);
  if ((options.deformation ?? 'smooth') === 'smooth') {
    try {
      const mesh = refineMesh(rig.mesh, options.density === undefined ? {} : { density: options.density });
      const weights = computeSkinWeights(mesh, rig.mesh, rig.skeleton, hierarchy);
      return { skeleton: rig.skeleton, hierarchy, mesh, weights, deformation: 'smooth', ...limitsOf(options, hierarchy) };
    } catch {
      // A shape the refiner cannot mesh still animates: the paper's rigid parts on the CDT.
    }
  }
  if (options.deformation === 'jointed') {
    try {
      const mesh = refineMesh(rig.mesh, options.density === undefined ? {} : { density: options.density });
      const jointed = precomputeJointedSkin(mesh, rig.mesh, rig.skeleton, hierarchy);
      return { skeleton: rig.skeleton, hierarchy, mesh, weights: partWeights(jointed.labels, hierarchy.boneHead.length), deformation: 'jointed', jointed, ...limitsOf(options, hierarchy) };
    } catch {
      // As for smooth: the paper's rigid parts on the CDT.
    }
  }
  const weights = rigidSkinWeights(rig.mesh, rig.skeleton, hierarchy);
  return { skeleton: rig.skeleton, hierarchy, mesh: rig.mesh, weights, deformation: 'rigid', ...limitsOf(options, hierarchy) };
}

/** The limits option when it fits the hierarchy (2 per bone), else nothing. */
function limitsOf(options: PuppetOptions, hierarchy: BoneHierarchy): { limits?: Float64Array } {
  const { limits } = options;
  if (!limits) return {};
  if (limits.length !== 2 * hierarchy.boneHead.length) throw new HoneError('BAD_ARGUMENT', `joint limits hold ${limits.length} numbers for ${hierarchy.boneHead.length} bones (want 2 per bone)`);
  return { limits: Float64Array.from(limits) };
}
