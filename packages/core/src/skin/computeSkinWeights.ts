import type { Skeleton, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { DeformationMesh } from '../refine/refineMesh.ts';
import { labelBoneRegions } from './labelBoneRegions.ts';
import { cutPartsAtJoints } from './cutPartsAtJoints.ts';
import { blendRadii } from './blendRadii.ts';

/** Smooth skinning weights: up to `bonesPerVertex` (transform, weight) pairs per vertex. */
export interface SkinWeights {
  /** Slots per vertex: 4. */
  readonly bonesPerVertex: number;
  /**
   * Transform ids, 4 per vertex (vertex v's at `4v .. 4v+3`): a bone id, or `boneCount` for the root's own
   * transform (the part at the root that belongs to no bone; see `poseSkeleton`). An unused slot holds 0 with
   * weight 0. With `pivots`, the slots are a chain: slot 0 the base (the deepest level the vertex follows
   * fully), each next slot a child bone of the previous one.
   */
  readonly bones: Uint16Array;
  /**
   * Weights, same layout, summing to 1 per vertex: the linear-blend-skinning weights. With `pivots`, slot i's
   * share of its chain level's turn is the sum of the weights from slot i on (may be negative where two ramps overlap).
   */
  readonly weights: Float32Array;
  /**
   * Optional: per transform id, the rest pivot `[x, y]` (image pixels) its bone turns about relative to its
   * parent (the head joint; the root's entry is unused). When present, `skinVertices` blends by angle about
   * these pivots (see `computeSkinWeights`) instead of blending matrices.
   */
  readonly pivots?: Float64Array;
  /** Optional: per vertex, the bone whose part it belongs to, or -1 for the root's own part. */
  readonly labels?: Int32Array;
  /** Optional: per bone, the blend radii about its head, pixels: from `inner` (ρ0) to `outer` (ρ1). */
  readonly inner?: Float64Array;
  readonly outer?: Float64Array;
}

/** Options of {@link computeSkinWeights}, merged over complete defaults. */
export interface SkinOptions {
  /** ρ1 / ρ0 of each blend about its pivot (> 1). Default 3: at 2 the linear triangles of the twisted band fold at ±90° on most characters (the continuous map does not). */
  readonly ratio?: number;
  /** Least width ρ1 − ρ0 of a blend, in mesh spacings (> 0). Default 3. */
  readonly minBand?: number;
  /** Shares below this (or above 1 − this) are rounded to 0 (to 1). Default 0.001. */
  readonly minWeight?: number;
}

/**
 * Computes smooth skinning weights on the deformation mesh automatically: each part turns in by a radial
 * ramp about its pivot, and a vertex's bones are blended by ANGLE about their shared pivots.
 *
 * Parts: the paper's pick regions (`labelBoneRegions`, via each vertex's CDT triangle), with each part's
 * border moved onto the chord through its pivot where that is nearer (`cutPartsAtJoints`). For bone k with
 * pivot (head) j, a vertex p of k's part or below takes the share s_k(p) = g(|p − j|) of k's turn relative
 * to its parent: g is 0 up to ρ0 (the farthest the part's border lies from j, so the border never tears),
 * 1 from ρ1 = max(ratio · ρ0, ρ0 + minBand) on, a smoothstep between (`blendRadii`).
 * Posing (`skinVertices`): p ↦ T_base ∘ R(j_1, s_1 Δ_1) ∘ R(j_2, s_2 Δ_2) … (p), Δ_i the bone's turn
 * relative to its parent. The LBS weights are also given (slot weights s_i − s_{i+1}).
 *
 * Why: harmonic weights (tried first) fold at the corners where a limb meets the body, because their
 * gradient runs AROUND the pivot; linear blend skinning of two turns about one pivot shrinks the band
 * towards the pivot and folds unless ρ1/ρ0 > e^1.08 ≈ 2.95, which made the band as long as the limb.
 * Blending the angle is exact: each vertex moves rigidly, and for a radial share the map's Jacobian
 * determinant is exactly 1 (det = 1 + Δ · ∂s/∂(arc) · |p − j| and ∂s/∂(arc) = 0), so the ramp can be as
 * short as the mesh allows and never folds in theory; a single bone's turn moves no point outside its part.
 * Limit: where the pivot lies deep inside the body (a shoulder joint at a branch point in the chest),
 * ρ0 stays as far as the part's border and the limb turns fully only beyond it.
 * @param mesh The deformation mesh (`refineMesh` of `cdt`), image pixels.
 * @param cdt The contour-only CDT the skeleton was built on (its vertices are the outer contour).
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param hierarchy From `buildBoneHierarchy` on `skeleton`.
 * @param options See {@link SkinOptions}.
 * @returns 4 (transform, weight) pairs per mesh vertex, the pivots, labels and blend radii.
 * @throws HoneError `NO_SKELETON` for more than 65,534 bones; `BAD_ARGUMENT` for a ratio that is not > 1,
 *   a minBand that is not > 0, or a mesh whose `cdtTriangle` does not match `cdt`.
 * @example const weights = computeSkinWeights(deformation, rig.mesh, rig.skeleton, buildBoneHierarchy(rig.skeleton));
 */
export function computeSkinWeights(mesh: DeformationMesh, cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy, options: SkinOptions = {}): SkinWeights {
  const ratio = options.ratio ?? 3;
  const minBand = options.minBand ?? 3;
  const minWeight = options.minWeight ?? 0.001;
  const boneCount = hierarchy.boneHead.length;
  if (boneCount > 65534) throw new HoneError('NO_SKELETON', `cannot skin to ${boneCount} bones`);
  if (!(ratio > 1)) throw new HoneError('BAD_ARGUMENT', `blend ratio ${ratio} is not above 1`);
  if (!(minBand > 0)) throw new HoneError('BAD_ARGUMENT', `least blend width ${minBand} is not above 0`);
  const cdtCount = cdt.triangles.length / 3;
  const vertexCount = mesh.vertices.length >> 1;
  const triangleLabels = labelBoneRegions(cdt, skeleton, hierarchy);
  const labels = new Int32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    const t = mesh.cdtTriangle[v];
    if (!(t >= 0 && t < cdtCount)) throw new HoneError('BAD_ARGUMENT', `mesh vertex ${v} links to CDT triangle ${t} of ${cdtCount}`);
    labels[v] = triangleLabels[t];
  }
  cutPartsAtJoints(mesh, cdt.vertices, labels, skeleton.joints, hierarchy);
  const radii = blendRadii(mesh, labels, skeleton.joints, hierarchy, ratio, minBand * mesh.spacing);
  const pivots = new Float64Array(2 * (boneCount + 1));
  for (let b = 0; b < boneCount; b++) {
    pivots[2 * b] = skeleton.joints[2 * hierarchy.boneHead[b]];
    pivots[2 * b + 1] = skeleton.joints[2 * hierarchy.boneHead[b] + 1];
  }
  const { bones, weights } = assembleWeights(mesh.vertices, labels, pivots, hierarchy, radii, minWeight);
  return { bonesPerVertex: SLOTS, bones, weights, pivots, labels, inner: radii.inner, outer: radii.outer };
}

const SLOTS = 4;

/**
 * Per vertex: the chain of transforms from the root down to its label, each bone's share of its turn, then
 * the base (deepest level followed fully) and up to 3 partial levels below it, as chain slots.
 */
function assembleWeights(
  vertices: Float64Array,
  labels: Int32Array,
  pivots: Float64Array,
  hierarchy: BoneHierarchy,
  radii: { inner: Float64Array; outer: Float64Array },
  minWeight: number,
): { bones: Uint16Array; weights: Float32Array } {
  const vertexCount = labels.length;
  const boneCount = hierarchy.boneHead.length;
  const bones = new Uint16Array(SLOTS * vertexCount);
  const weights = new Float32Array(SLOTS * vertexCount);
  const chain = new Int32Array(boneCount + 1);
  const share = new Float64Array(boneCount + 1);
  for (let v = 0; v < vertexCount; v++) {
    // chain[0] = the root's transform, then the bones from the root down to the label.
    let depth = 0;
    for (let b = labels[v]; b >= 0; b = hierarchy.boneParent[b]) chain[depth++] = b;
    chain.subarray(0, depth).reverse();
    for (let i = depth; i > 0; i--) chain[i] = chain[i - 1];
    chain[0] = boneCount;
    share[0] = 1;
    for (let i = 1; i <= depth; i++) {
      const b = chain[i];
      const rho = Math.hypot(vertices[2 * v] - pivots[2 * b], vertices[2 * v + 1] - pivots[2 * b + 1]);
      const s = ramp(rho, radii.inner[b], radii.outer[b]);
      share[i] = s < minWeight ? 0 : s > 1 - minWeight ? 1 : s;
    }
    let base = 0;
    while (base < depth && share[base + 1] === 1) base++;
    let last = depth;
    while (last > base && share[last] === 0) last--;
    let count = 0;
    for (let i = base + 1; i <= last; i++) {
      chain[base + 1 + count] = chain[i];
      share[base + 1 + count++] = share[i];
    }
    count = dropLevels(chain, share, base + 1, count);
    const o = SLOTS * v;
    bones[o] = chain[base];
    weights[o] = 1 - (count > 0 ? share[base + 1] : 0);
    for (let i = 0; i < count; i++) {
      bones[o + 1 + i] = chain[base + 1 + i];
      weights[o + 1 + i] = share[base + 1 + i] - (i + 1 < count ? share[base + 2 + i] : 0);
    }
  }
  return { bones, weights };
}

/**
 * Where more than 3 partial levels overlap (4 ramps at once), removes the level whose share is nearest its
 * child's: the child's turn then spans both (its Δ is measured from the grandparent), the least change.
 */
function dropLevels(chain: Int32Array, share: Float64Array, first: number, count: number): number {
  while (count > SLOTS - 1) {
    let best = 0;
    let bestGap = Infinity;
    for (let i = 0; i < count; i++) {
      const gap = Math.abs(share[first + i] - (i + 1 < count ? share[first + i + 1] : 0));
      if (gap < bestGap) {
        bestGap = gap;
        best = i;
      }
    }
    for (let i = best; i + 1 < count; i++) {
      chain[first + i] = chain[first + i + 1];
      share[first + i] = share[first + i + 1];
    }
    count--;
  }
  return count;
}

/**
 * 0 up to `inner`, 1 from `outer` on, a smoothstep in log ρ between: its gradient is radial about the pivot,
 * and the twist's shear ρ·∂share/∂ρ stays the same at every radius (a ramp linear in ρ shears the far side most).
 */
function ramp(rho: number, inner: number, outer: number): number {
  if (rho <= inner) return 0;
  if (rho >= outer) return 1;
  const u = Math.log(rho / inner) / Math.log(outer / inner);
  return u * u * (3 - 2 * u);
}
