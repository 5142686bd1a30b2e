/** Vertex-to-vertex adjacency of a triangle mesh, compressed rows: vertex v's neighbours are `others[starts[v] .. starts[v+1]-1]`. */
export interface VertexAdjacency {
  /** `vertexCount + 1` offsets into `others`. */
  readonly starts: Int32Array;
  /** Neighbour ids; an interior edge appears twice in each row (once per triangle), which floods and relaxations tolerate. */
  readonly others: Int32Array;
}

/**
 * The vertex adjacency of a triangle mesh (CSR), from its triangles alone.
 * @param triangles Vertex ids, 3 per triangle.
 * @param vertexCount Number of vertices (ids below it).
 * @returns Per vertex, its neighbours along triangle edges.
 * @example const { starts, others } = vertexAdjacency(mesh.triangles, mesh.vertices.length >> 1)
 */
export function vertexAdjacency(triangles: Uint32Array, vertexCount: number): VertexAdjacency {
  const starts = new Int32Array(vertexCount + 1);
  for (let e = 0; e < triangles.length; e++) {
    starts[triangles[e] + 1]++;
    starts[triangles[e % 3 === 2 ? e - 2 : e + 1] + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) starts[v + 1] += starts[v];
  const next = starts.slice(0, vertexCount);
  const others = new Int32Array(2 * triangles.length);
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    others[next[a]++] = b;
    others[next[b]++] = a;
  }
  return { starts, others };
}
