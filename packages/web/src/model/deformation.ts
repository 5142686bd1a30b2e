import { refineMesh, type DeformationMesh } from '../../../core/src/refine/refineMesh.ts';
import { estimateRefinedVertices } from '../../../core/src/refine/estimateRefinedVertices.ts';
import { buildBoneHierarchy, type BoneHierarchy } from '../../../core/src/hierarchy/buildBoneHierarchy.ts';
import { computeSkinWeights, type SkinWeights } from '../../../core/src/skin/computeSkinWeights.ts';
import { labelBoneRegions } from '../../../core/src/skin/labelBoneRegions.ts';
import { precomputeJointedSkinOfParts, type JointedSkin } from '../../../core/src/skin/precomputeJointedSkin.ts';
import { labelSkinParts } from '../../../core/src/skin/labelSkinParts.ts';
import { partWeights } from '../../../core/src/skin/partWeights.ts';
import type { RigData } from './types.ts';
import { pieceLabels, piecesHierarchy, pieceSkinWeights, attachedPieceParts } from './pieces.ts';

/**
 * How the posed picture follows the bones: jointed (each part follows its bone exactly, the seams between parts
 * bent by ARAP: the default), smooth (core's radial blends: never folds, but a limb whose pivot lies deep in the
 * body takes only part of its bone's turn) or rigid (the paper's regions: the seams tear).
 */
export type DeformMode = 'jointed' | 'smooth' | 'rigid';

/**
 * What the pose deforms, per rig and root: the refined mesh the picture is mapped on, the bone hierarchy,
 * and two sets of skinning weights (smooth: core's radial blends; rigid: the paper's regions, weight 1 each).
 */
export interface Deformation {
  readonly mesh: DeformationMesh;
  readonly hierarchy: BoneHierarchy;
  readonly smooth: SkinWeights;
  readonly rigid: SkinWeights;
  /**
   * The jointed mode's weights: each vertex with its part's bone (core's skin parts), what ARAP edits sculpt
   * against; posing in this mode solves `jointedSkin` instead (`posePoints`).
   */
  readonly jointed: SkinWeights;
  /** The jointed skin (pins and factored ARAP systems), or null where it could not be built (a piece with too few pins). */
  readonly jointedSkin: JointedSkin | null;
  /** Number of contour-CDT vertices: deformation vertices `0 .. cdtVertexCount-1` are the CDT's own. */
  readonly cdtVertexCount: number;
}

/**
 * Vertices the deformation mesh aims at. ARAP's per-frame solve must fit a 4 ms frame and its factorisation a
 * pointer-down; at about 2,500 vertices core solves in ~2 ms and factors in ~50 ms (measured in Node on char1),
 * while the skinned picture still bends smoothly.
 */
export const targetVertices = 2500;

const meshes = new WeakMap<RigData, DeformationMesh>();
const byRoot = new WeakMap<RigData, Map<number, Deformation>>();

/** The rig's deformation for a root joint (undefined: core's default root); cached. Throws core's HoneError (`smooth` when first read). */
export function deformationOf(rig: RigData, root?: number): Deformation {
  let mesh = meshes.get(rig);
  if (!mesh) meshes.set(rig, (mesh = refinedMesh(rig)));
  let table = byRoot.get(rig);
  if (!table) byRoot.set(rig, (table = new Map()));
  const key = root ?? -1;
  let d = table.get(key);
  if (!d) {
    // Several pieces: a forest, attached pieces hanging from their bones (model/pieces.ts).
    const hierarchy = rig.pieces ? piecesHierarchy({ ...rig, pieces: rig.pieces }, root) : buildBoneHierarchy(rig.skeleton, root);
    const rigidParts = rigidLabels(mesh, rig, hierarchy);
    const rigid = partWeights(rigidParts, hierarchy.boneHead.length);
    const jointedSkin = jointedSkinOf(mesh, rig, hierarchy, rigidParts);
    // Smooth weights (40–70 ms at the editor's mesh) only once the Smooth mode is used: the default is jointed.
    let smooth: SkinWeights | null = null;
    const pieces = rig.pieces;
    d = {
      mesh,
      hierarchy,
      jointed: jointedSkin ? partWeights(jointedSkin.labels, hierarchy.boneHead.length) : rigid,
      jointedSkin,
      get smooth() {
        if (!smooth) {
          const weights = computeSkinWeights(mesh, rig.mesh, rig.skeleton, hierarchy);
          smooth = pieces ? pieceSkinWeights(mesh, pieces, weights, rigid) : weights;
        }
        return smooth;
      },
      rigid,
      cdtVertexCount: rig.mesh.vertices.length >> 1,
    };
    table.set(key, d);
  }
  return d;
}

/** The refined mesh at a density that gives about `targetVertices` vertices (never finer than core's default). */
function refinedMesh(rig: RigData): DeformationMesh {
  const n = rig.mesh.vertices.length >> 1;
  // The interior count grows as density² (estimateRefinedVertices).
  const interiorAtOne = estimateRefinedVertices(rig.mesh, 1) - n;
  const density = Math.min(1, Math.max(0.05, Math.sqrt(Math.max(1, targetVertices - n) / Math.max(1, interiorAtOne))));
  return refineMesh(rig.mesh, { density });
}

/** The paper's rigid regions per deformation vertex: the bone of its CDT triangle, or -1 (the root's part). */
function rigidLabels(mesh: DeformationMesh, rig: RigData, hierarchy: BoneHierarchy): Int32Array {
  const labels = rig.pieces ? pieceLabels({ ...rig, pieces: rig.pieces }, hierarchy) : labelBoneRegions(rig.mesh, rig.skeleton, hierarchy);
  return Int32Array.from(mesh.cdtTriangle, (t) => labels[t]);
}

/**
 * The jointed skin of a rig, or null when core cannot build it (then the jointed mode poses as rigid parts). With
 * pieces, attached pieces take their rigid parts (as their smooth weights do, `pieceSkinWeights`), and the seams
 * between those parts bend too.
 */
function jointedSkinOf(mesh: DeformationMesh, rig: RigData, hierarchy: BoneHierarchy, rigidParts: Int32Array): JointedSkin | null {
  try {
    const parts = labelSkinParts(mesh, rig.mesh, rig.skeleton, hierarchy);
    return precomputeJointedSkinOfParts(mesh, rig.pieces ? attachedPieceParts(mesh, rig.pieces, parts, rigidParts) : parts, hierarchy);
  } catch {
    return null;
  }
}
