import type FlatQueue from 'flatqueue';

/**
 * Dijkstra along a mesh's edges, from the vertices the caller seeded: each gets its distance in pixels from the
 * nearest seed (edge lengths summed along the shortest path). Written by hand: the graph is the mesh's own
 * adjacency (`vertexAdjacency`), and no graph library takes it as flat arrays.
 * @param vertices Positions `[x0, y0, ...]`, image pixels.
 * @param starts Per vertex, where its neighbours begin in `others` (`vertexAdjacency`), length vertexCount + 1.
 * @param others Neighbour ids.
 * @param distance Per vertex, in and out: the seeds at their start distance (usually 0), every other vertex at
 *   Infinity; filled in place. Vertices farther than `limit` keep Infinity.
 * @param queue Holds the seeds, each pushed with its start distance; empty afterwards.
 * @param limit Largest distance worth spreading (pixels). Default Infinity.
 * @param reached Optional, called as `reached(to, from)` whenever `to` gets a shorter distance through `from` (to
 *   carry a seed's data along, e.g. its seam).
 * @example distance[seed] = 0; queue.push(seed, 0); spreadEdgeDistances(mesh.vertices, starts, others, distance, queue)
 */
export function spreadEdgeDistances(
  vertices: Float64Array, starts: Int32Array, others: Int32Array, distance: Float64Array, queue: FlatQueue<number>,
  limit = Infinity, reached?: (to: number, from: number) => void,
): void {
  while (queue.length > 0) {
    const d = queue.peekValue()!;
    const v = queue.pop()!;
    if (d > distance[v]) continue;
    for (let p = starts[v]; p < starts[v + 1]; p++) {
      const u = others[p];
      const next = d + Math.hypot(vertices[2 * u] - vertices[2 * v], vertices[2 * u + 1] - vertices[2 * v + 1]);
      if (next < distance[u] && next <= limit) {
        distance[u] = next;
        reached?.(u, v);
        queue.push(u, next);
      }
    }
  }
}
