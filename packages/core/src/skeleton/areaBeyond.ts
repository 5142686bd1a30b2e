import type { DualSubtreeAreas } from './dualSubtreeAreas.ts';

/**
 * The area (square pixels) of the part of the mesh reached from triangle `n` without entering its neighbour
 * `t`: what lies beyond their shared edge, seen from `t`. NaN when `t`–`n` is no tree edge of the adjacency
 * (possible only when the adjacency has cycles, i.e. a mesh with holes) or `n` is -1.
 *
 * @param areas The rooted subtree areas of the mesh.
 * @param t The triangle on the near side.
 * @param n The neighbouring triangle on the far side.
 * @example areaBeyond(dualSubtreeAreas(mesh), 4, 9) // 812.5
 */
export function areaBeyond(areas: DualSubtreeAreas, t: number, n: number): number {
  if (t < 0 || n < 0) return Number.NaN;
  if (areas.parent[n] === t) return areas.subtree[n];
  if (areas.parent[t] === n) return areas.subtree[areas.root[t]] - areas.subtree[t];
  return Number.NaN;
}

