import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import { orient2d } from 'robust-predicates';
import type { TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import { floodTriangles } from '../triangulate/floodTriangles.ts';
import { compactTriangles } from '../triangulate/compactTriangles.ts';

/**
 * Constrained Delaunay triangulation of a polygon with holes (closed rings) and extra points strictly inside it.
 *
 * Every ring's consecutive edges are constrained (Constrainautor). The triangles outside are flooded, never
 * across a ring edge, from two kinds of seed: those with a convex-hull edge that is not a ring edge (the
 * pockets between the hull and the outline), and, on every ring edge, the triangle on the side away from the
 * mesh (`insideSigns`), which also reaches into each hole where no hull edge is. No point-in-polygon test.
 * @param vertices All points `[x0, y0, ...]`, image pixels: the rings' and the interior ones.
 * @param rings Per ring, its vertex ids in order (closing edge from the last back to the first).
 * @param insideSigns Per ring, the sign of `orient2d(u, v, w)` for a ring edge u → v and a point w inside.
 * @returns A `TriMesh` over `vertices` (same ids; triangles counter-clockwise on screen, `orient` > 0),
 *   `neighbors` -1 on ring edges.
 * @throws HoneError `TRIANGULATION_FAILED` when a ring edge cannot be constrained (crossing edges,
 *   duplicate points) or nothing is left inside.
 * @example triangulateSteiner(points, [new Uint32Array([0, 1, 2, 3])], Int8Array.of(1))
 */
export function triangulateSteiner(vertices: Float64Array, rings: readonly Uint32Array[], insideSigns: Int8Array): TriMesh {
  const del = new Delaunator(vertices);
  const constrained = new Uint8Array(del.triangles.length);
  let ring = rings[0];
  let k = 0;
  try {
    const con = new Constrainautor(del);
    for (ring of rings) for (k = 0; k < ring.length; k++) con.constrainOne(ring[k], ring[k + 1 === ring.length ? 0 : k + 1]);
    for (let e = 0; e < del.triangles.length; e++) constrained[e] = con.isConstrained(e) ? 1 : 0;
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    throw new HoneError('TRIANGULATION_FAILED', `cannot constrain contour edge ${ring[k]}–${ring[(k + 1) % ring.length]} of the refined mesh: ${why}`);
  }
  const outside = seedOutside(del, constrained, rings, insideSigns);
  floodTriangles(del.halfedges, constrained, outside);
  const mesh = compactTriangles(vertices, del.triangles, del.halfedges, constrained, outside, 0);
  if (mesh.triangles.length === 0) throw new HoneError('TRIANGULATION_FAILED', 'the refined mesh has no triangle inside the contour');
  return mesh;
}

/** 1 for each triangle with an unconstrained hull edge or on the outer side of a ring edge: the flood's seeds. */
function seedOutside(del: Delaunator<Float64Array>, constrained: Uint8Array, rings: readonly Uint32Array[], insideSigns: Int8Array): Uint8Array {
  const { triangles, halfedges, coords } = del;
  const outside = new Uint8Array(halfedges.length / 3);
  const n = coords.length >> 1;
  const side = new Map<number, number>();
  rings.forEach((ring, r) => {
    for (let k = 0; k < ring.length; k++) side.set(ring[k] * n + ring[k + 1 === ring.length ? 0 : k + 1], insideSigns[r]);
  });
  for (let e = 0; e < halfedges.length; e++) {
    if (!constrained[e]) {
      if (halfedges[e] < 0) outside[(e / 3) | 0] = 1;
      continue;
    }
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    const c = triangles[e % 3 === 0 ? e + 2 : e - 1];
    const forward = side.get(a * n + b);
    const sign = forward ?? -(side.get(b * n + a) ?? 0);
    if (sign === 0) continue;
    const s = Math.sign(orient2d(coords[2 * a], coords[2 * a + 1], coords[2 * b], coords[2 * b + 1], coords[2 * c], coords[2 * c + 1]));
    if (s !== sign) outside[(e / 3) | 0] = 1;
  }
  return outside;
}
