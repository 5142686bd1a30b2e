import type { Rig } from '../pipeline/buildRig.ts';
import { refineMesh, type DeformationMesh } from '../refine/refineMesh.ts';
import { buildBoneHierarchy, type BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { computeSkinWeights, type SkinWeights } from '../skin/computeSkinWeights.ts';

/** What smooth posing needs beyond the rig: a refined mesh, the bone hierarchy and skinning weights. */
export interface Deformation {
  /** The refined deformation mesh (image pixels), linked to the rig's CDT. */
  readonly mesh: DeformationMesh;
  /** The skeleton hung from its root. */
  readonly hierarchy: BoneHierarchy;
  /** Linear-blend skinning weights of `mesh`'s vertices. */
  readonly weights: SkinWeights;
}

/** Options of {@link prepareDeformation}. */
export interface DeformationOptions {
  /** Density of the refined mesh (see `RefineOptions.density`). Default 1. */
  readonly density?: number;
  /** Root joint of the hierarchy. Default: the most central branch point. */
  readonly root?: number;
}

/**
 * Precomputes smooth posing for a rig: refines its CDT, builds the bone hierarchy and the skinning weights.
 * Done once per rig; every pose after that is a cheap `poseSkeleton` + `skinVertices`.
 * @throws HoneError from `refineMesh`, `buildBoneHierarchy` and `computeSkinWeights`.
 * @example const deformation = prepareDeformation(rig); deformation.mesh.vertices
 */
export function prepareDeformation(rig: Rig, options: DeformationOptions = {}): Deformation {
  const mesh = refineMesh(rig.mesh, { density: options.density });
  const hierarchy = buildBoneHierarchy(rig.skeleton, options.root);
  const weights = computeSkinWeights(mesh, rig.mesh, rig.skeleton, hierarchy);
  return { mesh, hierarchy, weights };
}
