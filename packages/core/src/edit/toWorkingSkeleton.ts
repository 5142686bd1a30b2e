import type { ChordalAxis, Skeleton } from '../types.ts';

/**
 * A skeleton as growable lists, for a few topology edits in a row (the editor's, dozens at most); ids are the
 * skeleton's. Same layouts as `Skeleton`, in image pixels: `joints` `[x0, y0, ...]`, `bones` `[a0, b0, ...]`,
 * `paths[k]` bone k's axis vertex ids from its first joint to its second, and `widths[j]` the local width of
 * the shape at joint j in pixels (what "near" means for that joint).
 */
export interface WorkingSkeleton {
  joints: number[];
  kinds: number[];
  triangles: number[];
  widths: number[];
  bones: number[];
  paths: number[][];
}

/**
 * Copies a skeleton into its editable form; a joint's width is the widest axis vertex its bones reach it at.
 * @param skeleton The skeleton (image pixels).
 * @param axis The axis its bone paths run on (for the widths); a path vertex it does not have counts as width 0.
 * @returns The working copy.
 * @example const w = toWorkingSkeleton(rig.skeleton, rig.axis)
 */
export function toWorkingSkeleton(skeleton: Skeleton, axis: ChordalAxis): WorkingSkeleton {
  const jointCount = skeleton.jointKinds.length;
  const widths = new Array<number>(jointCount).fill(0);
  const paths: number[][] = [];
  const { bones, bonePaths, bonePathStarts } = skeleton;
  for (let k = 0; k < bones.length >> 1; k++) {
    const path = Array.from(bonePaths.subarray(bonePathStarts[k], bonePathStarts[k + 1]));
    paths.push(path);
    widths[bones[2 * k]] = Math.max(widths[bones[2 * k]], axis.vertexWidths[path[0]] ?? 0);
    widths[bones[2 * k + 1]] = Math.max(widths[bones[2 * k + 1]], axis.vertexWidths[path[path.length - 1]] ?? 0);
  }
  return {
    joints: Array.from(skeleton.joints),
    kinds: Array.from(skeleton.jointKinds),
    triangles: Array.from(skeleton.jointTriangles),
    widths,
    bones: Array.from(bones),
    paths,
  };
}
