import type { Skeleton, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { DeformationMesh } from '../refine/refineMesh.ts';
import type { ArapPrecomputation } from '../arap/ArapPrecomputation.ts';
import { precomputeArap } from '../arap/precomputeArap.ts';
import { labelSkinParts } from './labelSkinParts.ts';
import { findSeamBands, type SeamBandOptions } from './findSeamBands.ts';
import { precomputeUntangling, type Untangling } from './untangleTriangles.ts';
import { measureSeamDistances, type SeamDistances } from './measureSeamDistances.ts';
import { BLEND_END } from './settleStillSeams.ts';

/** A jointed skin: rigid part cores pinned to their bones, the seam bands between them bent by ARAP. */
export interface JointedSkin {
  /** Per mesh vertex, its bone id or -1 (the root's own part). */
  readonly labels: Int32Array;
  /** Per mesh vertex, 1 when it lies in a seam band (solved), 0 when pinned to its part's bone. */
  readonly bands: Uint8Array;
  /** The pinned vertex ids, ascending: each follows its label's transform (`boneCount` for label -1, the root's). */
  readonly pins: Int32Array;
  /** The hierarchy's bone count: transform id `boneCount` is the root's own (`poseSkeleton`). */
  readonly boneCount: number;
  /** ARAP's factored systems for these pins (`precomputeArap`). */
  readonly arap: ArapPrecomputation;
  /** Scratch for `poseJointedSkin`: the pins' targets, `2 · pins.length` (overwritten by every pose). */
  readonly targets: Float64Array;
  /** For unfolding what ARAP folds (`untangleTriangles`): the band vertices may move. */
  readonly untangling: Untangling;
  /** The seams and the band vertices' distances from them (`settleStillSeams`: bands far from a bent seam go with their parts). */
  readonly seams: SeamDistances;
  /** Scratch for `poseJointedSkin`: per vertex, 1 for the band vertices the last pose settled onto their parts (`settleStillSeams`), which the untangling holds still. */
  readonly settled: Uint8Array;
}

/**
 * Precomputes a jointed skin: every vertex of a part moves rigidly with its bone, except in a band about each
 * joint's seam, where the mesh bends as rigidly as possible (ARAP, Igarashi et al. 2005) between the parts.
 *
 * Why beside the smooth skin (`computeSkinWeights`): a radial blend about the pivot must start beyond the part's
 * farthest border point, so where the pivot lies deep in the body (a shoulder at a branch point in the chest), a
 * limb takes only part of its bone's turn, or none (char1's arms). Here each part's core follows its bone exactly
 * (as the paper's rigid parts do) and the seam does not tear (as rigid parts do): the band between the cores is
 * solved each frame. The pins do not change with the pose, so the systems are factored once, here; each frame
 * is one `solveArap` (two back-substitutions), `settleStillSeams` (band vertices far from every seam that bends go
 * with their parts: ARAP alone bent the next joint's band too), then `untangleTriangles` on the band vertices: ARAP
 * does not guarantee against folds, and where a limb turned about a pivot deep in the body presses into it, band
 * triangles fold (the band vertices settled onto their parts are held). Over every single-bone turn by ±45° and
 * ±90° of the shared characters: 8 folded triangles once untangled (3 with every corner pinned), against the
 * rigid parts' 5,634 and ARAP's own 1,411; none in any limb's turn at ±90°. The smooth skin folds none either but
 * carries 19 of the 63 limb ends with its bone, this skin all 63.
 * @param mesh The deformation mesh (`refineMesh` of `cdt`), image pixels.
 * @param cdt The contour CDT the skeleton was built on.
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param hierarchy From `buildBoneHierarchy` on `skeleton`.
 * @param options The bands' reach (`findSeamBands`).
 * @returns The labels, bands, pins, factored systems, untangling, seam distances, and scratch for the pins' targets and the settled band vertices.
 * @throws HoneError `BAD_ARGUMENT` from `labelSkinParts` (a mesh not linked to `cdt`) or `precomputeArap` (a
 *   mesh piece with fewer than two pins, a singular system).
 * @example const skin = precomputeJointedSkin(deformation, rig.mesh, rig.skeleton, hierarchy); poseJointedSkin(skin, transforms)
 */
export function precomputeJointedSkin(mesh: DeformationMesh, cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy, options: SeamBandOptions = {}): JointedSkin {
  return precomputeJointedSkinOfParts(mesh, labelSkinParts(mesh, cdt, skeleton, hierarchy), hierarchy, options);
}

/**
 * `precomputeJointedSkin` for parts labelled by the caller: e.g. a rig of several pieces, whose attached pieces
 * move with the bones they hang on (the editor's pieces).
 * @param mesh The deformation mesh, image pixels.
 * @param labels Per mesh vertex, its bone id or -1 (the root's own part), e.g. `labelSkinParts`.
 * @param hierarchy The bone hierarchy the labels refer to.
 * @param options The bands' reach (`findSeamBands`).
 * @returns As `precomputeJointedSkin`.
 * @throws HoneError `BAD_ARGUMENT` when `labels` does not hold one label per vertex, or from `precomputeArap` (a mesh piece with fewer than two pins, a singular system).
 * @example const skin = precomputeJointedSkinOfParts(deformation, labels, hierarchy)
 */
export function precomputeJointedSkinOfParts(mesh: DeformationMesh, labels: Int32Array, hierarchy: BoneHierarchy, options: SeamBandOptions = {}): JointedSkin {
  if (labels.length !== mesh.vertices.length >> 1) throw new HoneError('BAD_ARGUMENT', `${labels.length} part labels for ${mesh.vertices.length >> 1} vertices`);
  const bands = findSeamBands(mesh, labels, hierarchy, mesh.spacing, options);
  const boneCount = hierarchy.boneHead.length;
  const pinList: number[] = [];
  for (let v = 0; v < labels.length; v++) if (!bands[v]) pinList.push(v);
  const pins = Int32Array.from(pinList);
  const untangling = precomputeUntangling(mesh.triangles, mesh.vertices, bands);
  // Distances past BLEND_END reaches are not needed: there a band vertex goes with its part.
  const seams = measureSeamDistances(mesh, labels, bands, hierarchy, options.reach ?? 1.5, (options.minReach ?? 2) * mesh.spacing, BLEND_END);
  return { labels, bands, pins, boneCount, arap: precomputeArap(mesh, pins), targets: new Float64Array(2 * pins.length), untangling, seams, settled: new Uint8Array(labels.length) };
}
