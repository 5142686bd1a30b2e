import { HoneError } from '../errors.ts';

/**
 * Marks the vertices of a set of triangles: a 0/1 flag per vertex, 1 when it belongs to a triangle of `region`.
 * @param vertexCount Number of vertices (`vertices.length / 2`).
 * @param triangles 3 vertex ids per triangle.
 * @param region Triangle ids (any order, repeats allowed).
 * @returns `vertexCount` bytes, 1 = in the region.
 * @throws HoneError `BAD_ARGUMENT` when a region id is not a triangle of the mesh.
 * @example regionVertices(mesh.vertices.length / 2, mesh.triangles, part.triangles)
 */
export function regionVertices(vertexCount: number, triangles: Uint32Array, region: Uint32Array): Uint8Array {
  const moved = new Uint8Array(vertexCount);
  const triangleCount = triangles.length / 3;
  for (let i = 0; i < region.length; i++) {
    const t = region[i];
    if (t >= triangleCount) {
      throw new HoneError('BAD_ARGUMENT', `region triangle ${t} is not one of the mesh's ${triangleCount} triangles`);
    }
    moved[triangles[3 * t]] = 1;
    moved[triangles[3 * t + 1]] = 1;
    moved[triangles[3 * t + 2]] = 1;
  }
  return moved;
}
