import type { SkinWeights } from './computeSkinWeights.ts';

/**
 * Skinning weights that move each vertex wholly with its part's bone: one slot per vertex, weight 1.
 * @param labels Per vertex, its bone id or -1 (the root's own part, transform id `boneCount`).
 * @param boneCount Number of bones (transform ids 0 .. boneCount, the last the root's).
 * @returns 4 slots per vertex, the unused ones holding `boneCount` with weight 0.
 * @example partWeights(jointed.labels, hierarchy.boneHead.length)
 */
export function partWeights(labels: Int32Array, boneCount: number): SkinWeights {
  const bones = new Uint16Array(4 * labels.length).fill(boneCount);
  const weights = new Float32Array(4 * labels.length);
  for (let v = 0; v < labels.length; v++) {
    bones[4 * v] = labels[v] < 0 ? boneCount : labels[v];
    weights[4 * v] = 1;
  }
  return { bonesPerVertex: 4, bones, weights };
}
