import type { Skeleton } from '../types.ts';
import type { WorkingSkeleton } from './toWorkingSkeleton.ts';

/**
 * Packs a working skeleton back into the flat typed arrays of `Skeleton` (bone paths concatenated, `bonePathStarts` cutting them).
 * @param w The working skeleton (image pixels).
 * @returns A new skeleton; nothing is shared with `w`.
 * @example fromWorkingSkeleton(toWorkingSkeleton(s, axis)) // equal to s
 */
export function fromWorkingSkeleton(w: WorkingSkeleton): Skeleton {
  const bonePathStarts = new Uint32Array(w.paths.length + 1);
  for (let k = 0; k < w.paths.length; k++) bonePathStarts[k + 1] = bonePathStarts[k] + w.paths[k].length;
  const bonePaths = new Uint32Array(bonePathStarts[w.paths.length]);
  for (let k = 0; k < w.paths.length; k++) bonePaths.set(w.paths[k], bonePathStarts[k]);
  return {
    joints: Float64Array.from(w.joints),
    jointKinds: Uint8Array.from(w.kinds),
    jointTriangles: Int32Array.from(w.triangles),
    bones: Uint32Array.from(w.bones),
    bonePaths,
    bonePathStarts,
  };
}

