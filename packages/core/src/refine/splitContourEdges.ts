import { orient2d } from 'robust-predicates';
import type { TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';

/** Points added on the contour's edges, and the boundary rings they make with the CDT's own points. */
export interface SplitContour {
  /** `[x0, y0, ...]` of the added points, image pixels; their vertex ids are `n, n + 1, ...` in this order. */
  readonly points: Float64Array;
  /** Per added point, the CDT triangle whose contour edge it lies on. */
  readonly triangles: Int32Array;
  /**
   * Per contour ring (the outer polygon, then each hole), its boundary vertex ids in ring order (ring point i,
   * then the points added on edge i → i + 1, ...; closing edge from the last back to the first).
   */
  readonly rings: readonly Uint32Array[];
  /**
   * Per ring, the sign of `orient2d(u, v, w)` (robust-predicates) for an edge u → v in ring order and a point
   * w inside the mesh: which side of the ring the mesh is on.
   */
  readonly insideSigns: Int8Array;
}

/**
 * Splits every contour edge longer than 1.5 × `spacing` evenly into `round(length / spacing)` pieces, so
 * boundary triangles are as fine as the interior ones.
 * @param cdt The contour CDT (vertices image pixels, `neighbors` -1 on contour edges).
 * @param spacing Target edge length in pixels (> 0).
 * @param starts The CDT's contour rings as `contourRings` gives them.
 * @returns The added points (in ring order), their CDT triangles, and the boundary rings.
 * @throws HoneError `TRIANGULATION_FAILED` when a ring edge is in no CDT triangle.
 * @example splitContourEdges(rig.mesh, 4, contourRings(rig.mesh)).rings[0] // [0, n, n + 1, 1, 2, ...]
 */
export function splitContourEdges(cdt: TriMesh, spacing: number, starts: Uint32Array): SplitContour {
  const { vertices } = cdt;
  const n = vertices.length >> 1;
  const next = successors(n, starts);
  const { edgeTriangle, insideSign } = contourEdgeTriangles(cdt, next);
  const pieces = new Int32Array(n);
  let added = 0;
  for (let i = 0; i < n; i++) {
    const j = next[i];
    if (edgeTriangle[i] < 0) throw new HoneError('TRIANGULATION_FAILED', `contour edge ${i}–${j} is in no CDT triangle`);
    const length = Math.hypot(vertices[2 * j] - vertices[2 * i], vertices[2 * j + 1] - vertices[2 * i + 1]);
    pieces[i] = Math.max(1, Math.round(length / spacing));
    added += pieces[i] - 1;
  }
  const points = new Float64Array(2 * added);
  const triangles = new Int32Array(added);
  const rings: Uint32Array[] = [];
  const insideSigns = new Int8Array(starts.length - 1);
  let count = 0;
  for (let r = 0; r + 1 < starts.length; r++) {
    const ring: number[] = [];
    insideSigns[r] = insideSign[starts[r]];
    for (let i = starts[r]; i < starts[r + 1]; i++) {
      const j = next[i];
      ring.push(i);
      for (let s = 1; s < pieces[i]; s++) {
        const f = s / pieces[i];
        points[2 * count] = vertices[2 * i] + f * (vertices[2 * j] - vertices[2 * i]);
        points[2 * count + 1] = vertices[2 * i + 1] + f * (vertices[2 * j + 1] - vertices[2 * i + 1]);
        triangles[count] = edgeTriangle[i];
        ring.push(n + count++);
      }
    }
    rings.push(Uint32Array.from(ring));
  }
  return { points, triangles, rings, insideSigns };
}

/** Per vertex, the next vertex of its ring. */
function successors(n: number, starts: Uint32Array): Int32Array {
  const next = new Int32Array(n);
  for (let r = 0; r + 1 < starts.length; r++) {
    for (let i = starts[r]; i < starts[r + 1]; i++) next[i] = i + 1 === starts[r + 1] ? starts[r] : i + 1;
  }
  return next;
}

/**
 * Per contour edge i → next[i], the CDT triangle that has it (-1 when missing), and the side of the edge that
 * triangle lies on (sign of `orient2d(i, next[i], third vertex)`).
 */
function contourEdgeTriangles(cdt: TriMesh, next: Int32Array): { edgeTriangle: Int32Array; insideSign: Int8Array } {
  const n = next.length;
  const edgeTriangle = new Int32Array(n).fill(-1);
  const insideSign = new Int8Array(n);
  const { vertices: v, triangles, neighbors } = cdt;
  for (let e = 0; e < triangles.length; e++) {
    if (neighbors[e] >= 0) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    const c = triangles[e % 3 === 0 ? e + 2 : e - 1];
    const i = next[a] === b ? a : next[b] === a ? b : -1;
    if (i < 0) continue;
    const j = next[i];
    edgeTriangle[i] = (e / 3) | 0;
    insideSign[i] = Math.sign(orient2d(v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1], v[2 * c], v[2 * c + 1])) as -1 | 0 | 1;
  }
  return { edgeTriangle, insideSign };
}
