/** Vertex-to-triangle incidence of a triangle mesh, compressed rows: vertex v's corners are `corners[starts[v] .. starts[v+1]-1]`. */
export interface VertexCorners {
  /** `vertexCount + 1` offsets into `corners`. */
  readonly starts: Int32Array;
  /** Corner ids `3·t + i`: vertex v is `triangles[3·t + i]`, so triangle t is `corner / 3 | 0` and v's opposite edge runs from corner `i + 1` to `i + 2` (mod 3). */
  readonly corners: Int32Array;
}

/**
 * The corners of each vertex of a triangle mesh (CSR), from its triangles alone.
 * @param triangles Vertex ids, 3 per triangle.
 * @param vertexCount Number of vertices (ids below it).
 * @returns Per vertex, the corners (triangle slots) it occupies, ascending.
 * @example const { starts, corners } = vertexCorners(mesh.triangles, mesh.vertices.length >> 1)
 */
export function vertexCorners(triangles: Uint32Array, vertexCount: number): VertexCorners {
  const starts = new Int32Array(vertexCount + 1);
  for (let e = 0; e < triangles.length; e++) starts[triangles[e] + 1]++;
  for (let v = 0; v < vertexCount; v++) starts[v + 1] += starts[v];
  const next = starts.slice(0, vertexCount);
  const corners = new Int32Array(triangles.length);
  for (let e = 0; e < triangles.length; e++) corners[next[triangles[e]]++] = e;
  return { starts, corners };
}
