import { HoneError } from '../errors.ts';
import { buildSparseSymmetric } from '../solve/buildSparseSymmetric.ts';
import { orderMinimumDegree } from '../solve/orderMinimumDegree.ts';

/**
 * A fill-reducing elimination order of a mesh's vertices for ARAP: approximate minimum degree on the mesh's edge graph,
 * the pattern of both ARAP systems before any vertex is pinned. It depends on the triangles only, so it is computed
 * once per mesh; `precomputeArap` given it orders the free vertices of any set of pins by it (dropping a pinned
 * vertex from an elimination order adds no fill), and a pointer-down skips the ordering, about a fifth of the
 * factorisation at 5k vertices (see `bench/arap.bench.ts`).
 * @param triangles Vertex ids, 3 per triangle.
 * @param vertexCount How many vertices the mesh has (vertices in no triangle are placed too).
 * @returns Every vertex id once, in elimination order.
 * @throws HoneError `BAD_ARGUMENT` when a triangle names a vertex outside `0 … vertexCount − 1`.
 * @example const ordering = orderArapVertices(mesh.triangles, mesh.vertices.length / 2); precomputeArap(mesh, pins, ordering)
 */
export function orderArapVertices(triangles: Uint32Array, vertexCount: number): Int32Array {
  if (triangles.length % 3 !== 0) throw new HoneError('BAD_ARGUMENT', 'triangles are not whole triples');
  for (let i = 0; i < triangles.length; i++) {
    if (triangles[i] >= vertexCount) throw new HoneError('BAD_ARGUMENT', `triangle ${Math.floor(i / 3)} names vertex ${triangles[i]}, the mesh has ${vertexCount}`);
  }
  // Lower-triangle triplets: each triangle's three edges (an edge shared by two triangles twice: summed, same
  // pattern) and every diagonal entry.
  const count = triangles.length + vertexCount;
  const rows = new Int32Array(count);
  const columns = new Int32Array(count);
  let t = 0;
  for (let i = 0; i < triangles.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[i + k];
      const b = triangles[i + (k === 2 ? 0 : k + 1)];
      rows[t] = Math.max(a, b);
      columns[t++] = Math.min(a, b);
    }
  }
  for (let v = 0; v < vertexCount; v++) {
    rows[t] = v;
    columns[t++] = v;
  }
  return orderMinimumDegree(buildSparseSymmetric(vertexCount, rows, columns, new Float64Array(count).fill(1)));
}
