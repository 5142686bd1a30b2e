import type { WorkingSkeleton } from './toWorkingSkeleton.ts';

/**
 * A deep copy of a working skeleton: each edit works on a copy, kept only when the result is sound.
 * @param w The working skeleton (image pixels).
 * @returns A copy sharing no list with `w`.
 * @example const trial = cloneWorkingSkeleton(w)
 */
export function cloneWorkingSkeleton(w: WorkingSkeleton): WorkingSkeleton {
  return {
    joints: [...w.joints],
    kinds: [...w.kinds],
    triangles: [...w.triangles],
    widths: [...w.widths],
    bones: [...w.bones],
    paths: w.paths.map((p) => [...p]),
  };
}
