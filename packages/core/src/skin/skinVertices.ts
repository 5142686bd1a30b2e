import type { BoneTransforms } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { SkinWeights } from './computeSkinWeights.ts';

/**
 * Linear blend skinning: each vertex moved by the weighted blend of its bones' affine transforms.
 *
 * Blends the 6 transform numbers first (Σ wᵢ·Tᵢ) and applies the blend once: the same result as blending
 * the transformed points, with fewer operations. Allocates nothing when `out` is given.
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
  const t = transforms;
  for (let v = 0, s = 0; v < vertexCount; v++, s += 4) {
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
