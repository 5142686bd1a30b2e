import { orderArapVertices } from '../../../core/src/arap/orderArapVertices.ts';

const orderings = new WeakMap<Uint32Array, Int32Array>();

/**
 * The ARAP elimination order of a deformation mesh's vertices (core's `orderArapVertices`), computed on the first
 * ARAP press on this mesh and kept: it depends on the triangles only, so each later press factors without ordering.
 * @param triangles The mesh's triangles, 3 vertex ids each (the cache's key: the same array gives the same order).
 * @param vertexCount The mesh's vertex count.
 */
export function arapOrderingOf(triangles: Uint32Array, vertexCount: number): Int32Array {
  let ordering = orderings.get(triangles);
  if (!ordering || ordering.length !== vertexCount) orderings.set(triangles, (ordering = orderArapVertices(triangles, vertexCount)));
  return ordering;
}
