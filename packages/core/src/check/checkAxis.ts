import type { ChordalAxis, TriMesh } from '../types.ts';

/**
 * Checks a chordal axis; returns the problems found, an empty list when it is fine.
 *
 * Checked: array lengths; edge ids in range, no loop edge, no repeated edge; the axis is connected with
 * edges = vertices − 1 + holes (a tree for a polygon without holes, one independent cycle per hole); widths finite and positive;
 * with a mesh, every vertex's triangle exists and holds the vertex (barycentric coordinates
 * >= -1e-9, so midpoints on the triangle's edges pass), hence every vertex lies in the polygon.
 * @param axis The axis (vertices `[x0, y0, ...]` in image pixels, edges `[i0, j0, ...]`).
 * @param mesh The triangulation the axis was extracted from, to check `vertexTriangles`.
 * @param holes How many holes the triangulated polygon has. Default 0.
 * @returns Human-readable problems, at most a few per kind.
 * @example expect(checkAxis(axis, mesh)).toEqual([])
 */
export function checkAxis(axis: ChordalAxis, mesh?: TriMesh, holes = 0): string[] {
  const { vertices, edges, vertexTriangles, vertexWidths } = axis;
  const n = vertices.length >> 1;
  if (vertices.length % 2 || edges.length % 2 || vertexTriangles.length !== n || vertexWidths.length !== n) {
    return [`array lengths: ${vertices.length} coordinates, ${edges.length} edge ids, ${vertexTriangles.length} triangles, ${vertexWidths.length} widths`];
  }
  const problems: string[] = [];
  if (n === 0) return ['the axis has no vertex'];
  const keys = new Float64Array(edges.length / 2);
  for (let e = 0; e < edges.length; e += 2) {
    const a = edges[e];
    const b = edges[e + 1];
    if (a >= n || b >= n) return [`edge ${e / 2} joins ${a}–${b}, beyond ${n} vertices`];
    if (a === b) problems.push(`edge ${e / 2} is a loop at vertex ${a}`);
    keys[e / 2] = Math.min(a, b) * n + Math.max(a, b);
  }
  keys.sort();
  for (let i = 0; i + 1 < keys.length; i++) if (keys[i] === keys[i + 1]) problems.push(`edge ${Math.floor(keys[i] / n)}–${keys[i] % n} repeated`);
  if (edges.length / 2 !== n - 1 + holes) problems.push(`${edges.length / 2} edges for ${n} vertices: ${holes ? `not ${holes} independent cycles` : 'not a tree'}`);
  const reached = countReached(n, edges);
  if (reached !== n) problems.push(`axis not connected: ${reached} of ${n} vertices reached from vertex 0`);
  for (let v = 0; v < n; v++) {
    if (!(vertexWidths[v] > 0 && Number.isFinite(vertexWidths[v])) && problems.length < 20) problems.push(`vertex ${v} has width ${vertexWidths[v]}`);
  }
  if (mesh) checkVertexTriangles(axis, mesh, problems);
  return problems;
}

function countReached(n: number, edges: Uint32Array): number {
  // Union-find over the edges: connectivity without building adjacency lists.
  const parent = new Int32Array(n);
  for (let v = 0; v < n; v++) parent[v] = v;
  const root = (v: number): number => {
    while (parent[v] !== v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (let e = 0; e < edges.length; e += 2) parent[root(edges[e])] = root(edges[e + 1]);
  const r = root(0);
  let reached = 0;
  for (let v = 0; v < n; v++) if (root(v) === r) reached++;
  return reached;
}

function checkVertexTriangles(axis: ChordalAxis, mesh: TriMesh, problems: string[]): void {
  const { vertices: p, triangles } = mesh;
  const count = triangles.length / 3;
  let bad = 0;
  for (let v = 0; v < axis.vertexTriangles.length && bad < 5; v++) {
    const t = axis.vertexTriangles[v];
    if (t < 0 || t >= count) {
      problems.push(`vertex ${v} has triangle ${t} of ${count}`);
      bad++;
      continue;
    }
    const a = 2 * triangles[3 * t];
    const b = 2 * triangles[3 * t + 1];
    const c = 2 * triangles[3 * t + 2];
    const x = axis.vertices[2 * v];
    const y = axis.vertices[2 * v + 1];
    const d = (p[b] - p[a]) * (p[c + 1] - p[a + 1]) - (p[b + 1] - p[a + 1]) * (p[c] - p[a]);
    const u = ((x - p[a]) * (p[c + 1] - p[a + 1]) - (y - p[a + 1]) * (p[c] - p[a])) / d;
    const w = ((p[b] - p[a]) * (y - p[a + 1]) - (p[b + 1] - p[a + 1]) * (x - p[a])) / d;
    if (!(u >= -1e-9 && w >= -1e-9 && u + w <= 1 + 1e-9)) {
      problems.push(`vertex ${v} (${x}, ${y}) lies outside its triangle ${t}`);
      bad++;
    }
  }
}
