import type { Skeleton, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { DeformationMesh } from '../refine/refineMesh.ts';
import { labelBoneRegions } from './labelBoneRegions.ts';
import { blendRadii } from './blendRadii.ts';

/** Smooth skinning weights: up to `bonesPerVertex` (bone, weight) pairs per vertex. */
export interface SkinWeights {
  /** Slots per vertex: 4. */
  readonly bonesPerVertex: number;
  /**
   * Transform ids, 4 per vertex (vertex v's at `4v .. 4v+3`): a bone id, or `boneCount` for the root's own
   * transform (the part at the root that belongs to no bone; see `poseSkeleton`). An unused slot holds 0 with weight 0.
   */
  readonly bones: Uint16Array;
  /** Weights, same layout, summing to 1 per vertex, largest magnitude first; in [0, 1] except where ramps of short bones overlap (then some are negative). */
  readonly weights: Float32Array;
}

/** Options of {@link computeSkinWeights}, merged over complete defaults. */
export interface SkinOptions {
  /**
   * Length of each blend as the ratio of its outer to its inner radius about the pivot (> 1). Default 4.5:
   * the least for which a ±90° turn folds no triangle in theory is e^1.08 ≈ 2.95 (see below); 4.5 leaves a
   * margin of 28 % in the Jacobian for the mesh's linear interpolation.
   */
  readonly ratio?: number;
  /** Weights of magnitude below this are dropped, then the rest renormalised. Default 0.001. */
  readonly minWeight?: number;
}

/**
 * Computes smooth skinning weights on the deformation mesh automatically: each part blends in radially
 * about its pivot, nested down the bone hierarchy.
 *
 * Parts: every CDT triangle is labelled with the bone whose part it is, by the paper's own pick regions
 * (`labelBoneRegions`), and every mesh vertex takes its CDT triangle's label. For bone k with pivot (head) j,
 * the share of a vertex p that moves with k and its children is
 *   W_k(p) = W_parent(p) · [p in k's part or below] · g(|p − j|),
 * where g is 0 up to ρ0 (the farthest the part's boundary with the rest of the body lies from j: the
 * armpit, the crotch), 1 from ρ1 = ratio · ρ0 on, and a smoothstep in log(|p − j|) between; bone k's own
 * weight is W_k minus its children's W, the root's transform keeps 1 − Σ W of the root's bones. A child's W
 * is not capped by its parent's, so a weight may be negative where two ramps overlap (short bones): the
 * weights still sum to 1, and each single bone's turn stays exactly radial.
 *
 * Why this and not harmonic or bounded biharmonic weights: those were tried first (harmonic, one LDLᵀ
 * factorisation per mesh): at ±90° they folded 8 to 130 triangles on every shared character, at the corners
 * where a limb meets the body, because a blend whose weight changes AROUND the pivot folds linear blend
 * skinning once |∂w/∂(arc)| · 2|p − j| > 1 (from det J = det M · (1 + ∇w · M⁻¹(R − I)(p − j)), M the blended
 * matrix). A weight that changes only WITH the distance to the pivot keeps det J = s · (s + ρ s′ g′) > 0,
 * s the blend's scale, which holds at 90° whenever ρ1/ρ0 > e^1.08. The consequences: at a single bone's turn
 * no point outside the moving part moves at all (its weights for that part are exactly 0), the part bends
 * smoothly over [ρ0, ρ1], and no triangle folds. Where more than 4 chain levels carry weight, the lightest
 * is folded into its neighbour towards the root.
 * @param mesh The deformation mesh (`refineMesh` of `cdt`), image pixels.
 * @param cdt The contour-only CDT the skeleton was built on.
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param hierarchy From `buildBoneHierarchy` on `skeleton`.
 * @param options See {@link SkinOptions}.
 * @returns 4 (transform, weight) pairs per mesh vertex.
 * @throws HoneError `NO_SKELETON` for more than 65,534 bones; `BAD_ARGUMENT` for a ratio that is not > 1
 *   or a mesh whose `cdtTriangle` does not match `cdt`.
 * @example const weights = computeSkinWeights(deformation, rig.mesh, rig.skeleton, buildBoneHierarchy(rig.skeleton));
 */
export function computeSkinWeights(mesh: DeformationMesh, cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy, options: SkinOptions = {}): SkinWeights {
  const ratio = options.ratio ?? 4.5;
  const minWeight = options.minWeight ?? 0.001;
  const boneCount = hierarchy.boneHead.length;
  if (boneCount > 65534) throw new HoneError('NO_SKELETON', `cannot skin to ${boneCount} bones`);
  if (!(ratio > 1)) throw new HoneError('BAD_ARGUMENT', `blend ratio ${ratio} is not above 1`);
  const cdtCount = cdt.triangles.length / 3;
  const vertexCount = mesh.vertices.length >> 1;
  const triangleLabels = labelBoneRegions(cdt, skeleton, hierarchy);
  const labels = new Int32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    const t = mesh.cdtTriangle[v];
    if (!(t >= 0 && t < cdtCount)) throw new HoneError('BAD_ARGUMENT', `mesh vertex ${v} links to CDT triangle ${t} of ${cdtCount}`);
    labels[v] = triangleLabels[t];
  }
  const radii = blendRadii(mesh, labels, skeleton.joints, hierarchy, ratio);
  return assembleWeights(mesh.vertices, labels, skeleton.joints, hierarchy, radii, minWeight);
}

const SLOTS = 4;

/** Per vertex: the chain of bones from its label up to the root, the nested shares, then the 4 heaviest. */
function assembleWeights(
  vertices: Float64Array,
  labels: Int32Array,
  joints: Float64Array,
  hierarchy: BoneHierarchy,
  radii: { inner: Float64Array; outer: Float64Array },
  minWeight: number,
): SkinWeights {
  const vertexCount = labels.length;
  const boneCount = hierarchy.boneHead.length;
  const bones = new Uint16Array(SLOTS * vertexCount);
  const weights = new Float32Array(SLOTS * vertexCount);
  const chain = new Int32Array(boneCount + 1);
  const share = new Float64Array(boneCount + 2);
  const levelBone = new Int32Array(boneCount + 1);
  const levelWeight = new Float64Array(boneCount + 1);
  const slotBone = new Int32Array(SLOTS);
  const slotWeight = new Float64Array(SLOTS);
  for (let v = 0; v < vertexCount; v++) {
    // chain[0] = the root's transform, then the bones from the root down to the label.
    let depth = 0;
    for (let b = labels[v]; b >= 0; b = hierarchy.boneParent[b]) chain[depth++] = b;
    chain.subarray(0, depth).reverse();
    share[0] = 1;
    for (let i = 0; i < depth; i++) {
      const b = chain[i];
      const head = hierarchy.boneHead[b];
      const rho = Math.hypot(vertices[2 * v] - joints[2 * head], vertices[2 * v + 1] - joints[2 * head + 1]);
      share[i + 1] = ramp(rho, radii.inner[b], radii.outer[b]);
    }
    share[depth + 1] = 0;
    let count = 0;
    for (let i = 0; i <= depth; i++) {
      const w = share[i] - share[i + 1];
      if (Math.abs(w) < minWeight) continue;
      levelBone[count] = i === 0 ? boneCount : chain[i - 1];
      levelWeight[count++] = w;
    }
    count = mergeLevels(levelBone, levelWeight, count);
    slotBone.fill(-1);
    slotWeight.fill(0);
    for (let i = 0; i < count; i++) insertTop(slotBone, slotWeight, levelBone[i], levelWeight[i]);
    writeSlots(bones, weights, v, slotBone, slotWeight);
  }
  return { bonesPerVertex: SLOTS, bones, weights };
}

/** 0 up to `inner`, 1 from `outer` on, a smoothstep in log(ρ) between: its gradient is radial about the pivot. */
function ramp(rho: number, inner: number, outer: number): number {
  if (rho <= inner) return 0;
  if (rho >= outer) return 1;
  const u = Math.log(rho / inner) / Math.log(outer / inner);
  return u * u * (3 - 2 * u);
}

function insertTop(slotBone: Int32Array, slotWeight: Float64Array, bone: number, weight: number): void {
  if (!(Math.abs(weight) > Math.abs(slotWeight[SLOTS - 1]))) return;
  let i = SLOTS - 1;
  for (; i > 0 && Math.abs(slotWeight[i - 1]) < Math.abs(weight); i--) {
    slotWeight[i] = slotWeight[i - 1];
    slotBone[i] = slotBone[i - 1];
  }
  slotWeight[i] = weight;
  slotBone[i] = bone;
}

/**
 * While more than 4 levels of the chain (root first) carry weight, folds the lightest into its neighbour
 * towards the root: the vertex then moves as if that bone's ramp were its child's, and the sum stays 1.
 */
function mergeLevels(levelBone: Int32Array, levelWeight: Float64Array, count: number): number {
  while (count > SLOTS) {
    let lightest = 0;
    for (let i = 1; i < count; i++) if (Math.abs(levelWeight[i]) < Math.abs(levelWeight[lightest])) lightest = i;
    const into = lightest > 0 ? lightest - 1 : 1;
    levelWeight[into] += levelWeight[lightest];
    for (let i = lightest; i + 1 < count; i++) {
      levelBone[i] = levelBone[i + 1];
      levelWeight[i] = levelWeight[i + 1];
    }
    count--;
  }
  return count;
}

function writeSlots(bones: Uint16Array, weights: Float32Array, v: number, slotBone: Int32Array, slotWeight: Float64Array): void {
  let sum = 0;
  for (let i = 0; i < SLOTS; i++) sum += slotWeight[i];
  for (let i = 0; i < SLOTS; i++) {
    bones[SLOTS * v + i] = slotBone[i] < 0 ? 0 : slotBone[i];
    weights[SLOTS * v + i] = slotWeight[i] / sum;
  }
}
