import type { BoneTransforms } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { SkinWeights } from './computeSkinWeights.ts';

/**
 * Skinning: each vertex moved by the blend of its bones' transforms, by angle when the weights carry pivots.
 *
 * - `weights.pivots` present (`computeSkinWeights`): slots are a chain (base, then child bones, unused slots
 *   holding the root's id), slot i's share s_i = Σ_{j ≥ i} w_j, and p ↦ T_base ∘ R(c_1, s_1 Δ_1) ∘
 *   R(c_2, s_2 Δ_2) … (p), where c_i is slot i's rest pivot and Δ_i = angle(T_i) − angle(T_{i−1}) wrapped to
 *   (−π, π] (so a bone turned by more than half a turn relative to its parent blends the short way). Each
 *   vertex moves rigidly: nothing shrinks. A vertex with one slot (most of them) costs one affine map.
 * - Otherwise, linear blend skinning: the 6 transform numbers are blended first (Σ wᵢ·Tᵢ) and applied once.
 * Allocates only a per-transform scratch of angles (angle mode) when `out` is given.
 * @param rest Rest positions `[x0, y0, ...]`, image pixels (origin top-left, y down).
 * @param weights From `computeSkinWeights` for the same vertices (4 slots per vertex).
 * @param transforms Per bone, 6 numbers in canvas `setTransform` layout (from `poseSkeleton`).
 * @param out Optional result array of `rest.length` (must not be `rest`).
 * @returns Posed positions, same layout as `rest` (`out` when given).
 * @throws HoneError `BAD_ARGUMENT` when the array sizes do not match or `out` is `rest`.
 * @example const posed = skinVertices(mesh.vertices, weights, poseSkeleton(h, joints, pose).transforms, posed);
 */
export function skinVertices(rest: Float64Array, weights: SkinWeights, transforms: BoneTransforms, out?: Float64Array): Float64Array {
  const vertexCount = rest.length >> 1;
  const { bones, weights: w } = weights;
  if (weights.bonesPerVertex !== 4 || bones.length !== 4 * vertexCount || w.length !== 4 * vertexCount) {
    throw new HoneError('BAD_ARGUMENT', `skin weights hold ${bones.length / 4} vertices, the mesh has ${vertexCount}`);
  }
  const result = out ?? new Float64Array(rest.length);
  if (result.length !== rest.length || result === rest) throw new HoneError('BAD_ARGUMENT', 'out must be a separate array of the rest length');
  if (weights.pivots) return skinByAngle(rest, weights, weights.pivots, transforms, result);
  const t = transforms;
  for (let v = 0, s = 0; v < vertexCount; v++, s += 4) {
    if (w[s + 1] === 0 && w[s + 2] === 0 && w[s + 3] === 0) {
      // One bone (a part's core, most of a mesh): its matrix times the slot's weight, as the full blend gives.
      const b = 6 * bones[s];
      const w0 = w[s];
      const x = rest[2 * v];
      const y = rest[2 * v + 1];
      result[2 * v] = w0 * t[b] * x + w0 * t[b + 2] * y + w0 * t[b + 4];
      result[2 * v + 1] = w0 * t[b + 1] * x + w0 * t[b + 3] * y + w0 * t[b + 5];
      continue;
    }
    const b0 = 6 * bones[s];
    const b1 = 6 * bones[s + 1];
    const b2 = 6 * bones[s + 2];
    const b3 = 6 * bones[s + 3];
    const w0 = w[s];
    const w1 = w[s + 1];
    const w2 = w[s + 2];
    const w3 = w[s + 3];
    const a = w0 * t[b0] + w1 * t[b1] + w2 * t[b2] + w3 * t[b3];
    const b = w0 * t[b0 + 1] + w1 * t[b1 + 1] + w2 * t[b2 + 1] + w3 * t[b3 + 1];
    const c = w0 * t[b0 + 2] + w1 * t[b1 + 2] + w2 * t[b2 + 2] + w3 * t[b3 + 2];
    const d = w0 * t[b0 + 3] + w1 * t[b1 + 3] + w2 * t[b2 + 3] + w3 * t[b3 + 3];
    const e = w0 * t[b0 + 4] + w1 * t[b1 + 4] + w2 * t[b2 + 4] + w3 * t[b3 + 4];
    const f = w0 * t[b0 + 5] + w1 * t[b1 + 5] + w2 * t[b2 + 5] + w3 * t[b3 + 5];
    const x = rest[2 * v];
    const y = rest[2 * v + 1];
    result[2 * v] = a * x + c * y + e;
    result[2 * v + 1] = b * x + d * y + f;
  }
  return result;
}

/**
 * The angle-blend mode of {@link skinVertices}: p ↦ T_base ∘ R(c_1, s_1 Δ_1) ∘ R(c_2, s_2 Δ_2) … (p), the
 * innermost level first, every share and pivot at rest (see `computeSkinWeights` for why this folds nothing).
 */
function skinByAngle(rest: Float64Array, weights: SkinWeights, pivots: Float64Array, t: BoneTransforms, result: Float64Array): Float64Array {
  const { bones, weights: w } = weights;
  const transformCount = t.length / 6;
  if (pivots.length !== 2 * transformCount) throw new HoneError('BAD_ARGUMENT', `skin weights have ${pivots.length / 2} pivots for ${transformCount} transforms`);
  const root = transformCount - 1;
  const angle = new Float64Array(transformCount);
  for (let k = 0; k < transformCount; k++) angle[k] = Math.atan2(t[6 * k + 1], t[6 * k]);
  const vertexCount = rest.length >> 1;
  for (let v = 0, s = 0; v < vertexCount; v++, s += 4) {
    let x = rest[2 * v];
    let y = rest[2 * v + 1];
    if (bones[s + 1] !== root) {
      let share = 0;
      for (let i = 3; i >= 1; i--) {
        share += w[s + i];
        if (share === 0) continue;
        const k = bones[s + i];
        let delta = angle[k] - angle[bones[s + i - 1]];
        if (delta > Math.PI) delta -= 2 * Math.PI;
        else if (delta <= -Math.PI) delta += 2 * Math.PI;
        const a = share * delta;
        // Fold the angle into [−π/2, π/2] (the cosine flips sign), then Taylor to a¹¹ and a¹²: errors below
        // 6e-8 there, and about three times cheaper than Math.sin with Math.cos.
        const h = a > HALF_PI ? Math.PI - a : a < -HALF_PI ? -Math.PI - a : a;
        const h2 = h * h;
        const sin = h * (1 + h2 * (S3 + h2 * (S5 + h2 * (S7 + h2 * (S9 + h2 * S11)))));
        const c = 1 + h2 * (C2 + h2 * (C4 + h2 * (C6 + h2 * (C8 + h2 * (C10 + h2 * C12)))));
        const cos = h === a ? c : -c;
        const dx = x - pivots[2 * k];
        const dy = y - pivots[2 * k + 1];
        x = pivots[2 * k] + cos * dx - sin * dy;
        y = pivots[2 * k + 1] + sin * dx + cos * dy;
      }
    }
    const b = 6 * bones[s];
    result[2 * v] = t[b] * x + t[b + 2] * y + t[b + 4];
    result[2 * v + 1] = t[b + 1] * x + t[b + 3] * y + t[b + 5];
  }
  return result;
}

const HALF_PI = Math.PI / 2;
const S3 = -1 / 6;
const S5 = 1 / 120;
const S7 = -1 / 5040;
const S9 = 1 / 362880;
const S11 = -1 / 39916800;
const C2 = -1 / 2;
const C4 = 1 / 24;
const C6 = -1 / 720;
const C8 = 1 / 40320;
const C10 = -1 / 3628800;
const C12 = 1 / 479001600;
