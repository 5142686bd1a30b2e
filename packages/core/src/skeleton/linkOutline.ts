import type { TriMesh } from '../types.ts';

/** The outline of a mesh as links between its vertices (outer contour and holes alike). */
export interface OutlineLinks {
  /** Per mesh vertex, the next vertex along the outline (the far end of its boundary edge), or -1 off the outline. */
  readonly next: Int32Array;
  /** Per mesh vertex, the previous vertex along the outline, or -1 off the outline. */
  readonly previous: Int32Array;
}

/**
 * Links every outline vertex of a mesh to its neighbours along the outline: the edges without a neighbour
 * (`neighbors` -1), followed in the triangles' winding.
 * @param mesh A triangle mesh with adjacency (`vertices` image pixels, `triangles` 3 ids each, `neighbors` -1 = none).
 * @returns `next` and `previous`, one entry per mesh vertex.
 * @example const { next } = linkOutline(rig.mesh); next[0] // the contour vertex after vertex 0
 */
export function linkOutline(mesh: TriMesh): OutlineLinks {
  const count = mesh.vertices.length >> 1;
  const next = new Int32Array(count).fill(-1);
  const previous = new Int32Array(count).fill(-1);
  for (let h = 0; h < mesh.triangles.length; h++) {
    if (mesh.neighbors[h] !== -1) continue;
    const a = mesh.triangles[h];
    const b = mesh.triangles[h % 3 === 2 ? h - 2 : h + 1];
    next[a] = b;
    previous[b] = a;
  }
  return { next, previous };
}
