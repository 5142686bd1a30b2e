import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';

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
  const outside = floodOutside(del.triangles, del.halfedges, constrained);
  const mesh = compact(vertices, del.triangles, del.halfedges, constrained, outside);
  if (mesh.triangles.length === 0) throw new HoneError('TRIANGULATION_FAILED', 'the refined mesh has no triangle inside the contour');
  return mesh;
}

/** 1 for each triangle outside the ring: flooded from unconstrained hull edges, never across a constrained edge. */
function floodOutside(triangles: Uint32Array, halfedges: Int32Array, constrained: Uint8Array): Uint8Array {
  const count = triangles.length / 3;
  const outside = new Uint8Array(count);
  const stack = new Int32Array(count);
  let top = 0;
  for (let e = 0; e < triangles.length; e++) {
    const t = (e / 3) | 0;
    if (halfedges[e] >= 0 || constrained[e] || outside[t]) continue;
    outside[t] = 1;
    stack[top++] = t;
  }
  while (top > 0) {
    const t = stack[--top];
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      const twin = halfedges[e];
      if (twin < 0 || constrained[e]) continue;
      const u = (twin / 3) | 0;
      if (outside[u]) continue;
      outside[u] = 1;
      stack[top++] = u;
    }
  }
  return outside;
}

function compact(vertices: Float64Array, triangles: Uint32Array, halfedges: Int32Array, constrained: Uint8Array, outside: Uint8Array): TriMesh {
  const count = outside.length;
  const newId = new Int32Array(count);
  let kept = 0;
  for (let t = 0; t < count; t++) newId[t] = outside[t] ? -1 : kept++;
  const outTriangles = new Uint32Array(3 * kept);
  const outNeighbors = new Int32Array(3 * kept);
  for (let t = 0; t < count; t++) {
    const id = newId[t];
    if (id < 0) continue;
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      outTriangles[3 * id + k] = triangles[e];
      const twin = halfedges[e];
      outNeighbors[3 * id + k] = twin < 0 || constrained[e] ? -1 : newId[(twin / 3) | 0];
    }
  }
  return { vertices, triangles: outTriangles, neighbors: outNeighbors };
}
