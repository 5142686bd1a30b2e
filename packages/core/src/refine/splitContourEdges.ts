import type { TriMesh } from '../types.ts';

/** Points added on the contour's edges, and the boundary ring they make with the polygon's own points. */
export interface SplitContour {
  /** `[x0, y0, ...]` of the added points, image pixels; their vertex ids are `n, n + 1, ...` in this order. */
  readonly points: Float64Array;
  /** Per added point, the CDT triangle whose contour edge it lies on. */
  readonly triangles: Int32Array;
  /** The boundary vertex ids in polygon order (polygon point i, then the points added on edge i → i + 1, ...). */
  readonly ring: Uint32Array;
}

/**
 * Splits every contour edge longer than 1.5 × `spacing` evenly into `round(length / spacing)` pieces, so
 * boundary triangles are as fine as the interior ones.
 * @param cdt The contour CDT; its first `n` vertices are the polygon (image pixels), `neighbors` -1 on contour edges.
 * @param spacing Target edge length in pixels (> 0).
 * @returns The added points (in ring order), their CDT triangles, and the boundary ring.
 * @example splitContourEdges(rig.mesh, 4).ring // [0, n, n + 1, 1, 2, ...]
 */
export function splitContourEdges(cdt: TriMesh, spacing: number): SplitContour {
  const { vertices } = cdt;
  const n = vertices.length >> 1;
  const edgeTriangle = contourEdgeTriangles(cdt, n);
  const pieces = new Int32Array(n);
  let added = 0;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    const length = Math.hypot(vertices[2 * j] - vertices[2 * i], vertices[2 * j + 1] - vertices[2 * i + 1]);
    pieces[i] = Math.max(1, Math.round(length / spacing));
    added += pieces[i] - 1;
  }
  const points = new Float64Array(2 * added);
  const triangles = new Int32Array(added);
  const ring = new Uint32Array(n + added);
  let next = 0;
  let r = 0;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    ring[r++] = i;
    for (let s = 1; s < pieces[i]; s++) {
      const f = s / pieces[i];
      points[2 * next] = vertices[2 * i] + f * (vertices[2 * j] - vertices[2 * i]);
      points[2 * next + 1] = vertices[2 * i + 1] + f * (vertices[2 * j + 1] - vertices[2 * i + 1]);
      triangles[next] = edgeTriangle[i];
      ring[r++] = n + next++;
    }
  }
  return { points, triangles, ring };
}

/** Per contour edge i → i + 1, the CDT triangle that has it (-1 when missing). */
function contourEdgeTriangles(cdt: TriMesh, n: number): Int32Array {
  const out = new Int32Array(n).fill(-1);
  const { triangles, neighbors } = cdt;
  for (let e = 0; e < triangles.length; e++) {
    if (neighbors[e] >= 0) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    if (b === (a + 1) % n) out[a] = (e / 3) | 0;
    else if (a === (b + 1) % n) out[b] = (e / 3) | 0;
  }
  return out;
}
