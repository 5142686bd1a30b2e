/** A mesh extended by a thin outward band (a skirt) along its boundary, in rest and deformed positions. */
export interface SkirtedMesh {
  /** Rest positions `[x0, y0, ...]`: the mesh's vertices, then one offset vertex per boundary vertex. */
  readonly rest: Float64Array;
  /** Deformed positions, same layout. */
  readonly deformed: Float64Array;
  /** The mesh's triangles, then two skirt triangles per boundary edge. */
  readonly triangles: Uint32Array;
  /** Per triangle of `triangles`, the mesh triangle it belongs to (a skirt triangle: the one on its edge). */
  readonly owners: Uint32Array;
}

/** Longest offset, in margins, at a sharp corner (a miter limit). */
const MITER_LIMIT = 2;

/**
 * Adds a skirt `margin` pixels wide outside the mesh's boundary, in both rest and deformed positions.
 *
 * A contour CDT has its vertices on the centres of the boundary pixels, so on its own it draws only half
 * of each boundary pixel and cuts anti-aliased edges. The skirt carries the texture a little beyond the
 * boundary: each boundary vertex gets one offset vertex along the mean outward normal of its boundary
 * edges (mitered, so the band has the same width along both edges), computed separately in the rest and
 * in the deformed mesh, so the band turns with the part it borders. Boundary edges are those used by one
 * triangle only; the outward side is the side away from the triangle's third vertex (either winding works).
 *
 * @param rest Rest positions `[x0, y0, ...]`, image pixels.
 * @param deformed Deformed positions, same layout.
 * @param triangles 3 vertex ids per triangle.
 * @param margin Band width in pixels (≥ 0).
 * @returns The extended mesh (new arrays; the inputs are not modified).
 * @example skirtMesh(mesh.vertices, deformed, mesh.triangles, 1.5)
 */
export function skirtMesh(rest: Float64Array, deformed: Float64Array, triangles: Uint32Array, margin: number): SkirtedMesh {
  const vertexCount = rest.length >> 1;
  const boundary = boundaryEdges(triangles);
  const edgeCount = boundary.length / 4;
  // Number the boundary vertices: vertex v gets skirt vertex vertexCount + slot[v].
  const slot = new Int32Array(vertexCount).fill(-1);
  let skirtCount = 0;
  for (let e = 0; e < edgeCount; e++) {
    for (const v of [boundary[4 * e], boundary[4 * e + 1]]) if (slot[v] < 0) slot[v] = skirtCount++;
  }
  const outRest = new Float64Array(2 * (vertexCount + skirtCount));
  const outDeformed = new Float64Array(2 * (vertexCount + skirtCount));
  outRest.set(rest);
  outDeformed.set(deformed);
  offsetVertices(rest, boundary, slot, skirtCount, margin, outRest, vertexCount);
  offsetVertices(deformed, boundary, slot, skirtCount, margin, outDeformed, vertexCount);
  const outTriangles = new Uint32Array(triangles.length + 6 * edgeCount);
  const owners = new Uint32Array(outTriangles.length / 3);
  outTriangles.set(triangles);
  for (let t = 0; t < triangles.length / 3; t++) owners[t] = t;
  for (let e = 0, o = triangles.length, t = triangles.length / 3; e < edgeCount; e++) {
    const a = boundary[4 * e], b = boundary[4 * e + 1];
    const a2 = vertexCount + slot[a], b2 = vertexCount + slot[b];
    outTriangles[o++] = a; outTriangles[o++] = b; outTriangles[o++] = b2;
    outTriangles[o++] = a; outTriangles[o++] = b2; outTriangles[o++] = a2;
    owners[t++] = boundary[4 * e + 3];
    owners[t++] = boundary[4 * e + 3];
  }
  return { rest: outRest, deformed: outDeformed, triangles: outTriangles, owners };
}

/** Boundary edges `[a, b, c, t, ...]`: edge a→b used by triangle t only, c its third vertex; in triangle order. */
function boundaryEdges(triangles: Uint32Array): Uint32Array {
  // Typed buckets instead of a Map (this runs once per rendered frame): the half-edges grouped by their lower
  // vertex (a counting sort), then each group scanned for the same upper vertex. Groups are a vertex's degree.
  const m = triangles.length;
  let n = 0;
  for (let i = 0; i < m; i++) if (triangles[i] >= n) n = triangles[i] + 1;
  const start = new Int32Array(n + 1);
  const next = (i: number) => (i % 3 === 2 ? i - 2 : i + 1);
  for (let i = 0; i < m; i++) start[Math.min(triangles[i], triangles[next(i)]) + 1]++;
  for (let v = 0; v < n; v++) start[v + 1] += start[v];
  const fill = start.slice(0, n);
  const upper = new Int32Array(m);
  const half = new Int32Array(m);
  for (let i = 0; i < m; i++) {
    const a = triangles[i], b = triangles[next(i)];
    const p = fill[a < b ? a : b]++;
    upper[p] = a < b ? b : a;
    half[p] = i;
  }
  const single = new Uint8Array(m);
  let count = 0;
  for (let v = 0; v < n; v++) {
    for (let p = start[v]; p < start[v + 1]; p++) {
      let uses = 0;
      for (let q = start[v]; q < start[v + 1]; q++) if (upper[q] === upper[p]) uses++;
      if (uses === 1) {
        single[half[p]] = 1;
        count++;
      }
    }
  }
  const out = new Uint32Array(4 * count);
  for (let i = 0, o = 0; i < m; i++) {
    if (!single[i]) continue;
    const t = (i / 3) | 0;
    out[o++] = triangles[i];
    out[o++] = triangles[next(i)];
    out[o++] = triangles[3 * t + ((i - 3 * t + 2) % 3)];
    out[o++] = t;
  }
  return out;
}

/** Writes the offset position of every boundary vertex's skirt vertex into `out` (after `vertexCount` vertices). */
function offsetVertices(
  positions: Float64Array,
  boundary: Uint32Array,
  slot: Int32Array,
  skirtCount: number,
  margin: number,
  out: Float64Array,
  vertexCount: number,
): void {
  const sum = new Float64Array(2 * skirtCount);
  const edges = new Uint8Array(skirtCount);
  for (let e = 0; e < boundary.length / 4; e++) {
    const a = boundary[4 * e], b = boundary[4 * e + 1], c = boundary[4 * e + 2];
    const ax = positions[2 * a], ay = positions[2 * a + 1];
    const ex = positions[2 * b] - ax, ey = positions[2 * b + 1] - ay;
    const length = Math.hypot(ex, ey);
    if (length === 0) continue;
    let nx = ey / length, ny = -ex / length;
    if ((positions[2 * c] - ax) * nx + (positions[2 * c + 1] - ay) * ny > 0) {
      nx = -nx;
      ny = -ny;
    }
    for (const v of [a, b]) {
      sum[2 * slot[v]] += nx;
      sum[2 * slot[v] + 1] += ny;
      edges[slot[v]]++;
    }
  }
  for (let v = 0; v < vertexCount; v++) {
    const s = slot[v];
    if (s < 0) continue;
    const sx = sum[2 * s], sy = sum[2 * s + 1];
    const squared = sx * sx + sy * sy;
    // Miter: (n1 + n2) · k / |n1 + n2|² projects to 1 on each of the k unit normals.
    let scale = squared > 1e-12 ? (margin * edges[s]) / squared : 0;
    scale = Math.min(scale, (MITER_LIMIT * margin) / Math.sqrt(Math.max(squared, 1e-24)));
    out[2 * (vertexCount + s)] = positions[2 * v] + sx * scale;
    out[2 * (vertexCount + s) + 1] = positions[2 * v + 1] + sy * scale;
  }
}
