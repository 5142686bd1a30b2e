import type { Skeleton, TriMesh } from '../types.ts';
import { JointKind } from '../types.ts';
import { HoneError } from '../errors.ts';
import { circumcircle } from '../skeleton/circumcircle.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { DeformationMesh } from '../refine/refineMesh.ts';
import { labelSkinParts } from './labelSkinParts.ts';
import { blendRadii } from './blendRadii.ts';
import { blendShare } from './blendShare.ts';
import { tuneBlendBands } from './tuneBlendBands.ts';
import { foldingBands } from './foldingBands.ts';

/** Smooth skinning weights: up to `bonesPerVertex` (transform, weight) pairs per vertex. */
export interface SkinWeights {
  /** Slots per vertex: 4. */
  readonly bonesPerVertex: number;
  /**
   * Transform ids, 4 per vertex (vertex v's at `4v .. 4v+3`): a bone id, or `boneCount` for the root's own
   * transform (the part at the root that belongs to no bone; see `poseSkeleton`). An unused slot holds
   * `boneCount` with weight 0. With `pivots`, the slots are a chain: slot 0 the base (the deepest level the vertex follows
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
  /**
   * Least ρ1 / ρ0 of each blend about its pivot (> 1): each bone gets the shortest band from this on that folds
   * nothing at ±`maxTurn` (`tuneBlendBands`). Default 1.6: the twist's shear at 90° is then at most 5.
   */
  readonly ratio?: number;
  /** Least width ρ1 − ρ0 of a blend, in mesh spacings (> 0). Default 2. */
  readonly minBand?: number;
  /** The single-bone turn, radians, that every band is checked to take without folding (> 0). Default 1.15 · π/2, a margin over ±90° for compound poses. */
  readonly maxTurn?: number;
  /** The turn of every bone at once in the compound poses checked (`foldingBands`), radians; 0 skips the check. Default π/2. */
  readonly compoundTurn?: number;
  /** Shares below this (or above 1 − this) are rounded to 0 (to 1). Default 0.001. */
  readonly minWeight?: number;
}

/**
 * Computes smooth skinning weights on the deformation mesh automatically: each part turns in by a radial
 * ramp about its pivot, and a vertex's bones are blended by ANGLE about their shared pivots.
 *
 * Parts: the paper's pick regions (`labelBoneRegions`, via each vertex's CDT triangle), each part's border
 * moved onto its limb root where that is nearer its pivot (`cutPartsAtJoints`: the chord through a point of
 * the bone whose ends lie nearest the pivot, i.e. where the limb leaves the body). For bone k with pivot
 * (head) j, a vertex p of k's part or below takes the share s_k(p) = g(|p − j|) of k's turn relative to its
 * parent: 0 up to ρ0, 1 from ρ1 on, a smoothstep in log ρ between (`blendShare`). Posing (`skinVertices`):
 * p ↦ T_base ∘ R(j_1, s_1 Δ_1) ∘ R(j_2, s_2 Δ_2) … (p), Δ_i the bone's turn relative to its parent. The LBS
 * weights are also given (slot weights s_i − s_{i+1}).
 *
 * Bands (`tuneBlendBands`), per bone, parents first: ρ0 starts at the part's border radius (so the border
 * never tears), is pushed past every vertex of the part that lies strictly inside an ancestor's band (or, for a
 * connector, past everything its descendants turn), and the
 * band is the shortest, from ρ1/ρ0 = `ratio` on, whose single-bone turn by ±`maxTurn` folds no triangle.
 * Then compound poses and each bone alone at ±`maxTurn`, through the assembled weights (`foldingBands`), widen
 * any band that still folds, a safety net for the mesh.
 *
 * Slots: a vertex follows its base and at most 3 partial levels below it. A level turned by 0 whose child is
 * turned by 0 too is dropped exactly (connectors in series: a chest, then a shoulder to its limb root). Where a
 * vertex still needs a 4th level, the deepest level's ρ0 is pushed past it and the bands are tuned again: merging
 * two turned levels about different pivots (what `dropLevels` must do otherwise) moves the vertex by up to the
 * pivots' distance times the turn, which tore and folded char4's arm (a connector, a limb-root bone, a 15 px
 * elbow bone and the forearm all at one vertex).
 *
 * Why: harmonic weights (tried first) fold at the corners where a limb meets the body, because their
 * gradient runs AROUND the pivot; linear blend skinning of two turns about one pivot shrinks the band and
 * folds unless ρ1/ρ0 > e^1.08 ≈ 2.95. Blending the angle is exact: each vertex moves rigidly, and for a
 * radial share the map's Jacobian determinant is exactly 1 (det = 1 + Δ · ∂s/∂(arc) · |p − j| and
 * ∂s/∂(arc) = 0). Composed levels keep det = 1 only where at most one level's share varies and the deeper
 * ones are 0, which is what pushing ρ0 past the ancestors' bands guarantees: compound poses of any angles
 * cannot fold in the continuum, only the linear triangles can (which the checks catch). The earlier radial
 * blend with overlapping bands folded 2,000 triangles in ±60° compound poses of char3.
 * Connectors (bones with children whose own segment lies inside the body: shorter than their part's border
 * radius, or from a branch point to a joint inside its junction disc, e.g. to a limb root, `findLimbRoot`) give
 * way: they are tuned after their subtree, so a limb that starts at a limb root blends in from about half its
 * width out (the root chord's ends) instead of from the depth of the branch point.
 * Limits: where the pivot lies deep inside the body (a shoulder at a branch point in the chest, no limb root), or a part
 * borders a sibling along a long seam (two legs), ρ0 stays as far as that border and the limb turns fully
 * only beyond it; where a limb's band covers its child's joint (a long band from a deep pivot), the child's ρ0
 * is pushed past it. Short connectors between branch points (a chest) give way to the limbs below them instead.
 * @param mesh The deformation mesh (`refineMesh` of `cdt`), image pixels.
 * @param cdt The contour-only CDT the skeleton was built on (its vertices are the outer contour).
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param hierarchy From `buildBoneHierarchy` on `skeleton`.
 * @param options See {@link SkinOptions}.
 * @returns 4 (transform, weight) pairs per mesh vertex, the pivots, labels and blend radii.
 * @throws HoneError `NO_SKELETON` for more than 65,534 bones; `BAD_ARGUMENT` for a ratio that is not > 1,
 *   a minBand or maxTurn that is not > 0, or a mesh whose `cdtTriangle` does not match `cdt`.
 * @example const weights = computeSkinWeights(deformation, rig.mesh, rig.skeleton, buildBoneHierarchy(rig.skeleton));
 */
export function computeSkinWeights(mesh: DeformationMesh, cdt: TriMesh, skeleton: Skeleton, hierarchy: BoneHierarchy, options: SkinOptions = {}): SkinWeights {
  const ratio = options.ratio ?? 1.6;
  const minBand = options.minBand ?? 2;
  const maxTurn = options.maxTurn ?? 1.15 * (Math.PI / 2);
  const compoundTurn = options.compoundTurn ?? Math.PI / 2;
  const minWeight = options.minWeight ?? 0.001;
  const boneCount = hierarchy.boneHead.length;
  if (boneCount > 65534) throw new HoneError('NO_SKELETON', `cannot skin to ${boneCount} bones`);
  if (!(ratio > 1)) throw new HoneError('BAD_ARGUMENT', `blend ratio ${ratio} is not above 1`);
  if (!(maxTurn > 0)) throw new HoneError('BAD_ARGUMENT', `largest checked turn ${maxTurn} is not above 0`);
  if (!(minBand > 0)) throw new HoneError('BAD_ARGUMENT', `least blend width ${minBand} is not above 0`);
  const labels = labelSkinParts(mesh, cdt, skeleton, hierarchy);
  const border = blendRadii(mesh, labels, skeleton.joints, hierarchy, 2, 0).inner;
  const pivots = new Float64Array(2 * (boneCount + 1));
  for (let b = 0; b < boneCount; b++) {
    pivots[2 * b] = skeleton.joints[2 * hierarchy.boneHead[b]];
    pivots[2 * b + 1] = skeleton.joints[2 * hierarchy.boneHead[b] + 1];
  }
  const ratios = RATIOS.filter((r) => r >= ratio);
  const skip = new Int32Array(boneCount);
  const deferred = connectors(skeleton, cdt, hierarchy, border);
  const tuning = { maxTurn, deferred, ratios: ratios.length > 0 ? ratios : [ratio], growSteps: 4, minBand: minBand * mesh.spacing, spacing: mesh.spacing, skip };
  let radii = { inner: border, outer: border };
  let assembled: { bones: Uint16Array; weights: Float32Array; crowded: boolean } = { bones: new Uint16Array(0), weights: new Float32Array(0), crowded: false };
  const start = Float64Array.from(border);
  let crowdedRounds = 0;
  for (let round = 0; round <= COMPOUND_ROUNDS; round++) {
    const inner = Float64Array.from(start);
    radii = { inner, outer: tuneBlendBands(mesh, labels, pivots, hierarchy, inner, tuning) };
    assembled = assembleWeights(mesh.vertices, labels, pivots, hierarchy, radii, minWeight, start);
    if (assembled.crowded && crowdedRounds++ < CROWDED_ROUNDS) {
      round--;
      continue;
    }
    if (round === COMPOUND_ROUNDS || !(compoundTurn > 0)) break;
    const weights = { bonesPerVertex: SLOTS, ...assembled, pivots, inner: radii.inner, outer: radii.outer };
    const blame = foldingBands(mesh, weights, hierarchy, skeleton.joints, compoundTurn, maxTurn);
    let any = false;
    for (let b = 0; b < boneCount; b++) if (blame[b]) { skip[b]++; any = true; }
    if (!any) break;
  }
  const { bones, weights } = assembled;
  return { bonesPerVertex: SLOTS, bones, weights, pivots, labels, inner: radii.inner, outer: radii.outer };
}

const SLOTS = 4;

/** Rounds of widening the bands that fold in compound poses (`foldingBands`). */
const COMPOUND_ROUNDS = 8;

/** Rounds of pushing out the deepest band where a vertex needs more chain levels than the slots hold. */
const CROWDED_ROUNDS = 16;

/** Blend ratios ρ1 / ρ0 tried per bone, shortest first (`tuneBlendBands`); shear at 90° from 5.0 down to 1.3. */
const RATIOS = [1.6, 1.8, 2, 2.3, 2.7, 3.2, 4, 5, 6.5];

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
  floor: Float64Array,
): { bones: Uint16Array; weights: Float32Array; crowded: boolean } {
  const vertexCount = labels.length;
  const boneCount = hierarchy.boneHead.length;
  const bones = new Uint16Array(SLOTS * vertexCount);
  const weights = new Float32Array(SLOTS * vertexCount);
  const chain = new Int32Array(boneCount + 1);
  const share = new Float64Array(boneCount + 1);
  let crowded = false;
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
      const s = blendShare(rho, radii.inner[b], radii.outer[b]);
      share[i] = s < minWeight ? 0 : s > 1 - minWeight ? 1 : s;
    }
    let base = 0;
    while (base < depth && share[base + 1] === 1) base++;
    let last = depth;
    while (last > base && share[last] === 0) last--;
    let count = 0;
    for (let i = base + 1; i <= last; i++) {
      // A level turned by 0 whose child is turned by 0 too is exactly the identity and the reference of nothing
      // that turns (its child's Δ is measured from the child's parent, kept): dropping it is exact. Such runs
      // are connectors in series (a chest, then a shoulder to its limb root), which would fill the 4 slots.
      if (share[i] === 0 && i < last && share[i + 1] === 0) continue;
      chain[base + 1 + count] = chain[i];
      share[base + 1 + count++] = share[i];
    }
    if (count > SLOTS - 1) {
      // Too many levels for the slots: the deepest one's ρ0 must pass this vertex (see `computeSkinWeights`).
      const d = chain[base + count];
      floor[d] = Math.max(floor[d], Math.hypot(vertices[2 * v] - pivots[2 * d], vertices[2 * v + 1] - pivots[2 * d + 1]));
      crowded = true;
    }
    count = dropLevels(chain, share, base + 1, count);
    const o = SLOTS * v;
    bones.fill(boneCount, o, o + SLOTS);
    bones[o] = chain[base];
    weights[o] = 1 - (count > 0 ? share[base + 1] : 0);
    for (let i = 0; i < count; i++) {
      bones[o + 1 + i] = chain[base + 1 + i];
      weights[o + 1 + i] = share[base + 1 + i] - (i + 1 < count ? share[base + 2 + i] : 0);
    }
  }
  return { bones, weights, crowded };
}


/**
 * Connectors: bones with children whose own segment lies inside the body where they start, so that none of it
 * would turn with the bone anyway: shorter than their part's border radius (a stretch of chest between two
 * branch points), or from a branch point to a joint inside the branch's disc (its junction triangle's
 * circumcircle: the bone from a shoulder's branch point to the limb root, see `findLimbRoot`).
 */
function connectors(skeleton: Skeleton, cdt: TriMesh, hierarchy: BoneHierarchy, border: Float64Array): Uint8Array {
  const { boneHead, boneTail, boneParent } = hierarchy;
  const { joints, jointKinds, jointTriangles } = skeleton;
  const out = new Uint8Array(boneHead.length);
  const parentOfSome = new Uint8Array(boneHead.length);
  for (let k = 0; k < boneHead.length; k++) if (boneParent[k] >= 0) parentOfSome[boneParent[k]] = 1;
  for (let k = 0; k < boneHead.length; k++) {
    const [head, tail] = [boneHead[k], boneTail[k]];
    const length = Math.hypot(joints[2 * tail] - joints[2 * head], joints[2 * tail + 1] - joints[2 * head + 1]);
    const t = jointTriangles[head];
    const disc = jointKinds[head] === JointKind.branch && t >= 0 && t < cdt.triangles.length / 3 ? circumcircle(cdt, t) : null;
    const inDisc = disc !== null && Math.hypot(joints[2 * tail] - disc.x, joints[2 * tail + 1] - disc.y) < disc.r;
    out[k] = parentOfSome[k] && (length < border[k] || inDisc) ? 1 : 0;
  }
  return out;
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
