import type { TriMesh } from '../types.ts';

/**
 * Copies the triangles of a delaunator triangulation that carry one mark into a fresh `TriMesh`,
 * renumbering them and their neighbours; the shared last step of `triangulatePolygon` and `triangulateSteiner`.
 * @param vertices The points `[x0, y0, ...]`, image pixels; used as the mesh's `vertices` as is (not copied).
 * @param triangles Delaunator's triangles (3 vertex ids per triangle).
 * @param halfedges Delaunator's half-edge twins (per half-edge, its twin or -1 on the hull).
 * @param wall Per half-edge, 1 on contour edges (their neighbour becomes -1), else 0.
 * @param side Per triangle, its mark; triangles with `side[t] === keep` are kept, in order.
 * @param keep The mark of the triangles to keep.
 * @returns The kept triangles with `neighbors` -1 on walls and hull edges. Never throws.
 * @example const mesh = compactTriangles(coords, del.triangles, del.halfedges, wall, side, 1);
 */
export function compactTriangles(
  vertices: Float64Array,
  triangles: Uint32Array,
  halfedges: Int32Array,
  wall: Uint8Array,
  side: Uint8Array,
  keep: number,
): TriMesh {
  const count = side.length;
  const newId = new Int32Array(count);
  let kept = 0;
  for (let t = 0; t < count; t++) newId[t] = side[t] === keep ? kept++ : -1;
  const outTriangles = new Uint32Array(3 * kept);
  const outNeighbors = new Int32Array(3 * kept);
  for (let t = 0; t < count; t++) {
    const id = newId[t];
    if (id < 0) continue;
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      outTriangles[3 * id + k] = triangles[e];
      const twin = halfedges[e];
      outNeighbors[3 * id + k] = twin < 0 || wall[e] ? -1 : newId[(twin / 3) | 0];
    }
  }
  return { vertices, triangles: outTriangles, neighbors: outNeighbors };
}
