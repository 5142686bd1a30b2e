import type { TriMesh } from '../types.ts';
import { HoneError, isHoneError } from '../errors.ts';
import { splitContourEdges, type SplitContour } from './splitContourEdges.ts';
import { interiorPoints, type InteriorPoints } from './interiorPoints.ts';
import { triangulateSteiner } from './triangulateSteiner.ts';
import { contourRings } from './contourRings.ts';
import { meshSpacing } from './meshSpacing.ts';
import { estimateRefinedVertices } from './estimateRefinedVertices.ts';

/**
 * The mesh that deforms: a refined triangulation of the contour polygon, linked to the paper's contour CDT.
 *
 * Vertex ids, in this order:
 * - `0 .. n-1`: the CDT's points (the polygon's, then each hole's), the same ids as in the contour CDT (so both
 *   meshes share the contour);
 * - `n .. boundaryVertexCount-1`: points added on contour edges (only when the spacing is finer than the contour's);
 * - `boundaryVertexCount ..`: interior (Steiner) points.
 *
 * `neighbors` is `-1` exactly on boundary edges (the outline and the holes' outlines, possibly split); triangles are
 * counter-clockwise on screen (`orient` > 0), as in every `TriMesh`.
 */
export interface DeformationMesh extends TriMesh {
  /**
   * Per vertex, the id of a contour-CDT triangle holding it (a contour vertex: one of its triangles; a
   * point on a contour edge: that edge's triangle), so the paper's pick region (CDT triangle ids) maps to
   * refined vertices.
   */
  readonly cdtTriangle: Int32Array;
  /** Number of vertices on the contour: ids below it lie on the boundary, ids from it on are interior. */
  readonly boundaryVertexCount: number;
  /** The spacing of the interior points in pixels (the target edge length). */
  readonly spacing: number;
}

/** Options of {@link refineMesh}, merged over complete defaults. */
export interface RefineOptions {
  /**
   * Linear density: interior points are spaced `meshSpacing(cdt, density)` pixels apart, a length taken from the
   * shape's area and mean width (not from its contour's sampling, so the polygon's detail does not change the mesh),
   * divided by `density`; the vertex count grows as `density²`. Default 1: about 1,000 vertices on an 80×110 px
   * sprite, 3,000 on a 500 px drawing such as char1; density 2.7 gives about 20,000 on char1. Range (0, 20].
   */
  readonly density?: number;
  /** Largest vertex count accepted (the estimate from area and spacing is checked first). Default 200,000. */
  readonly maxVertices?: number;
}

/** How many times the contour's split is coarsened (×2 each) when the refined CDT cannot be constrained. */
const RETRIES = 3;

/** Interior points stay this fraction of the spacing away from the contour, so no triangle is a sliver. */
const MARGIN = 0.5;

/**
 * Refines the contour CDT into a well-shaped deformation mesh covering exactly the same polygon (holes stay empty).
 *
 * Interior points are a hexagonal grid of spacing `h` = `meshSpacing(cdt, density)` (equilateral triangles in the
 * bulk), dropped where closer than `h / 2` to the contour; contour edges longer than `1.5 h` are split evenly. All
 * points are triangulated by delaunator, every contour (sub)edge is constrained by Constrainautor, and the
 * triangles outside the polygon are dropped. Where Constrainautor fails on an edge split into a long run of points
 * collinear only up to rounding, the contour is split half as finely (up to 3 times) and the mesh built again. The grid is anchored at the image origin, so the mesh does
 * not depend on the CDT's triangle order. The rings (outline, holes) are read off the CDT's boundary edges
 * (`contourRings`), so a CDT with holes works as one without.
 *
 * @param cdt The contour-only CDT (`ClassifiedMesh` or `TriMesh` of `triangulatePolygon`): its vertices ARE
 *   the outer polygon's points then each hole's in order (`[x0, y0, ...]`, image pixels, origin top-left,
 *   y down), `neighbors` -1 on contour edges.
 * @param options See {@link RefineOptions}.
 * @returns The refined mesh with `cdtTriangle` linking each vertex to the CDT.
 * @throws HoneError `BAD_ARGUMENT` for a density that is not in (0, 20] or a mesh over `maxVertices`;
 *   `TRIANGULATION_FAILED` when the CDT is empty, its boundary edges do not make rings of consecutive ids,
 *   or the contour cannot be constrained even split 8 times more coarsely.
 * @example const deformation = refineMesh(rig.mesh); deformation.cdtTriangle[v] // CDT triangle of vertex v
 */
export function refineMesh(cdt: TriMesh, options: RefineOptions = {}): DeformationMesh {
  const density = options.density ?? 1;
  const maxVertices = options.maxVertices ?? 200_000;
  if (!(density > 0 && density <= 20)) throw new HoneError('BAD_ARGUMENT', `mesh density ${density} is not in (0, 20]`);
  const n = cdt.vertices.length >> 1;
  if (n < 3 || cdt.triangles.length === 0) throw new HoneError('TRIANGULATION_FAILED', 'the contour CDT has no triangle to refine');
  const starts = contourRings(cdt);
  const { spacing } = meshSpacing(cdt, density, starts);
  const estimate = estimateRefinedVertices(cdt, density, starts);
  if (estimate > maxVertices) {
    throw new HoneError('BAD_ARGUMENT', `density ${density} would make about ${Math.round(estimate)} vertices; the limit is ${maxVertices}`);
  }
  const inner = interiorPoints(cdt, spacing, MARGIN * spacing, starts);
  // Constrainautor can fail on long runs of split points that are collinear only up to rounding (a polygon whose
  // edges are many spacings long): the contour is then split half as finely, and again, before giving up.
  for (let tries = 0; ; tries++) {
    try {
      return assemble(cdt, n, splitContourEdges(cdt, spacing * 2 ** tries, starts), inner, spacing);
    } catch (error) {
      if (tries === RETRIES || !isHoneError(error) || error.code !== 'TRIANGULATION_FAILED') throw error;
    }
  }
}

/** The refined mesh from the CDT's points, the split contour and the interior points. */
function assemble(cdt: TriMesh, n: number, boundary: SplitContour, inner: InteriorPoints, spacing: number): DeformationMesh {
  const boundaryVertexCount = n + (boundary.points.length >> 1);
  const total = boundaryVertexCount + (inner.points.length >> 1);
  const vertices = new Float64Array(2 * total);
  vertices.set(cdt.vertices.subarray(0, 2 * n), 0);
  vertices.set(boundary.points, 2 * n);
  vertices.set(inner.points, 2 * boundaryVertexCount);
  const cdtTriangle = new Int32Array(total);
  cdtTriangle.set(contourVertexTriangles(cdt, n), 0);
  cdtTriangle.set(boundary.triangles, n);
  cdtTriangle.set(inner.triangles, boundaryVertexCount);
  const mesh = triangulateSteiner(vertices, boundary.rings, boundary.insideSigns);
  return { ...mesh, cdtTriangle, boundaryVertexCount, spacing };
}

/** Per polygon vertex, the lowest-id CDT triangle that uses it (-1 for a vertex no triangle uses). */
function contourVertexTriangles(cdt: TriMesh, n: number): Int32Array {
  const out = new Int32Array(n).fill(-1);
  for (let e = cdt.triangles.length - 1; e >= 0; e--) {
    const v = cdt.triangles[e];
    if (v < n) out[v] = (e / 3) | 0;
  }
  return out;
}
