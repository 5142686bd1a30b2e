import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import { floodTriangles } from '../triangulate/floodTriangles.ts';
import { compactTriangles } from '../triangulate/compactTriangles.ts';

/**
 * Constrained Delaunay triangulation of a polygon ring with extra points strictly inside it.
 *
 * The ring's consecutive edges are constrained (Constrainautor); the triangles outside the ring are those
 * reached from a convex-hull edge that is not a ring edge without crossing a ring edge (every pocket
 * between the hull and a simple polygon has such a lid), so no point-in-polygon test is needed.
 * @param vertices All points `[x0, y0, ...]`, image pixels: the ring's and the interior ones.
 * @param ring Vertex ids of the boundary in order (closing edge from the last back to the first).
 * @returns A `TriMesh` over `vertices` (same ids; triangles counter-clockwise on screen, `orient` > 0),
 *   `neighbors` -1 on ring edges.
 * @throws HoneError `TRIANGULATION_FAILED` when a ring edge cannot be constrained (crossing edges,
 *   duplicate points) or nothing is left inside.
 * @example triangulateSteiner(points, new Uint32Array([0, 1, 2, 3]))
 */
export function triangulateSteiner(vertices: Float64Array, ring: Uint32Array): TriMesh {
  const del = new Delaunator(vertices);
  const constrained = new Uint8Array(del.triangles.length);
  let k = 0;
  try {
    const con = new Constrainautor(del);
    for (; k < ring.length; k++) con.constrainOne(ring[k], ring[k + 1 === ring.length ? 0 : k + 1]);
    for (let e = 0; e < del.triangles.length; e++) constrained[e] = con.isConstrained(e) ? 1 : 0;
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    throw new HoneError('TRIANGULATION_FAILED', `cannot constrain contour edge ${ring[k]}–${ring[(k + 1) % ring.length]} of the refined mesh: ${why}`);
  }
  const outside = seedOutside(del.halfedges, constrained);
  floodTriangles(del.halfedges, constrained, outside);
  const mesh = compactTriangles(vertices, del.triangles, del.halfedges, constrained, outside, 0);
  if (mesh.triangles.length === 0) throw new HoneError('TRIANGULATION_FAILED', 'the refined mesh has no triangle inside the contour');
  return mesh;
}

/** 1 for each triangle with an unconstrained hull edge: the seeds of the outside flood (never across a constrained edge). */
function seedOutside(halfedges: Int32Array, constrained: Uint8Array): Uint8Array {
  const outside = new Uint8Array(halfedges.length / 3);
  for (let e = 0; e < halfedges.length; e++) {
    if (halfedges[e] < 0 && !constrained[e]) outside[(e / 3) | 0] = 1;
  }
  return outside;
}
