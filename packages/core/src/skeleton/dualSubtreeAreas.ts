import type { TriMesh } from '../types.ts';

/** Areas of the subtrees of the mesh's triangle adjacency, rooted at triangle 0 (per connected piece, its first triangle). */
export interface DualSubtreeAreas {
  /** Per triangle: its parent in the breadth-first tree over `neighbors`, or -1 for a root. */
  readonly parent: Int32Array;
  /** Per triangle: the root of its tree (its connected piece). */
  readonly root: Int32Array;
  /** Per triangle: the area (square pixels) of its subtree, itself included. */
  readonly subtree: Float64Array;
  /** The whole mesh's area in square pixels. */
  readonly total: number;
}

/**
 * Roots the triangle adjacency (a tree for the contour CDT of a polygon without holes) and sums triangle areas
 * per subtree, so that the area beyond any interior edge is read in O(1) (see `areaBeyond`).
 *
 * @param mesh A triangle mesh (`neighbors` -1 on contour edges), image pixels.
 * @example const { total } = dualSubtreeAreas(mesh)
 */
export function dualSubtreeAreas(mesh: TriMesh): DualSubtreeAreas {
  const { vertices, triangles, neighbors } = mesh;
  const count = triangles.length / 3;
  const parent = new Int32Array(count).fill(-2);
  const subtree = new Float64Array(count);
  const rootOf = new Int32Array(count);
  const order = new Int32Array(count);
  let tail = 0;
  for (let root = 0; root < count; root++) {
    if (parent[root] !== -2) continue;
    parent[root] = -1;
    rootOf[root] = root;
    let head = tail;
    order[tail++] = root;
    while (head < tail) {
      const t = order[head++];
      for (let k = 0; k < 3; k++) {
        const n = neighbors[3 * t + k];
        if (n < 0 || parent[n] !== -2) continue;
        parent[n] = t;
        rootOf[n] = root;
        order[tail++] = n;
      }
    }
  }
  let total = 0;
  for (let t = 0; t < count; t++) {
    const a = 2 * triangles[3 * t];
    const b = 2 * triangles[3 * t + 1];
    const c = 2 * triangles[3 * t + 2];
    const cross = (vertices[b] - vertices[a]) * (vertices[c + 1] - vertices[a + 1]) - (vertices[b + 1] - vertices[a + 1]) * (vertices[c] - vertices[a]);
    subtree[t] = Math.abs(cross) / 2;
    total += subtree[t];
  }
  // Children come after their parent in breadth-first order: summing backwards accumulates whole subtrees.
  for (let i = count - 1; i > 0; i--) {
    const t = order[i];
    if (parent[t] >= 0) subtree[parent[t]] += subtree[t];
  }
  return { parent, root: rootOf, subtree, total };
}
