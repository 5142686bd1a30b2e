// Test and bench meshes for ARAP: a triangulated bar, and a star-shaped "character" of a chosen size.
import Delaunator from 'delaunator';
import type { TriMesh } from '../../src/types.ts';

/** A `cols × rows` grid of vertices spaced `spacing` px apart from (x0, y0), each cell split into two triangles. */
export function barMesh(cols: number, rows: number, spacing: number, x0 = 0, y0 = 0): TriMesh {
  const vertices = new Float64Array(2 * cols * rows);
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      vertices[2 * (r * cols + c)] = x0 + c * spacing;
      vertices[2 * (r * cols + c) + 1] = y0 + r * spacing;
    }
  }
  const triangles: number[] = [];
  for (let r = 0; r + 1 < rows; r++) {
    for (let c = 0; c + 1 < cols; c++) {
      const a = r * cols + c;
      const b = a + 1;
      const d = a + cols;
      const e = d + 1;
      // Alternate the diagonal so that the bar has no preferred shear direction.
      if ((r + c) % 2 === 0) triangles.push(a, b, e, a, e, d);
      else triangles.push(a, b, d, b, e, d);
    }
  }
  return withNeighbors(vertices, Uint32Array.from(triangles));
}

/**
 * A five-armed star ("a character with a head, two arms, two legs") filled with a regular grid and its
 * outline sampled at the same spacing, Delaunay-triangulated, with about `targetVertices` vertices.
 * Centre (500, 500), outer radius 450 px.
 */
export function starMesh(targetVertices: number): TriMesh {
  const radius = (theta: number): number => 450 * (0.55 + 0.45 * Math.cos(5 * theta)) + 40;
  // Area of r(θ) = ½∫r² dθ; pick the spacing so that area / h² + perimeter / h ≈ target.
  let area = 0;
  let perimeter = 0;
  const steps = 2000;
  for (let i = 0; i < steps; i++) {
    const t0 = (2 * Math.PI * i) / steps;
    const t1 = (2 * Math.PI * (i + 1)) / steps;
    area += 0.5 * radius(t0) ** 2 * (t1 - t0);
    perimeter += Math.hypot(radius(t1) * Math.cos(t1) - radius(t0) * Math.cos(t0), radius(t1) * Math.sin(t1) - radius(t0) * Math.sin(t0));
  }
  // Solve target = area/h² + perimeter/h for h (interior grid count plus outline count).
  const h = (perimeter + Math.sqrt(perimeter * perimeter + 4 * targetVertices * area)) / (2 * targetVertices);
  const outline: number[] = [];
  const outlineCount = Math.round(perimeter / h);
  for (let i = 0; i < outlineCount; i++) {
    // Sample by arc length, approximately, by walking the fine polyline.
    const theta = arcLengthAngle(radius, (i / outlineCount) * perimeter, steps);
    outline.push(500 + radius(theta) * Math.cos(theta), 500 + radius(theta) * Math.sin(theta));
  }
  const points = outline.slice();
  for (let y = 500 - 500; y <= 1000; y += h) {
    for (let x = 0; x <= 1000; x += h) {
      const theta = Math.atan2(y - 500, x - 500);
      if (Math.hypot(x - 500, y - 500) < radius(theta) - 0.6 * h) points.push(x, y);
    }
  }
  const delaunay = new Delaunator(Float64Array.from(points));
  const kept: number[] = [];
  const tri = delaunay.triangles;
  for (let t = 0; t < tri.length; t += 3) {
    const cx = (points[2 * tri[t]] + points[2 * tri[t + 1]] + points[2 * tri[t + 2]]) / 3;
    const cy = (points[2 * tri[t] + 1] + points[2 * tri[t + 1] + 1] + points[2 * tri[t + 2] + 1]) / 3;
    if (insidePolygon(outline, cx, cy)) kept.push(tri[t], tri[t + 1], tri[t + 2]);
  }
  return withNeighbors(Float64Array.from(points), Uint32Array.from(kept));
}

function arcLengthAngle(radius: (t: number) => number, target: number, steps: number): number {
  let length = 0;
  for (let i = 0; i < steps; i++) {
    const t0 = (2 * Math.PI * i) / steps;
    const t1 = (2 * Math.PI * (i + 1)) / steps;
    const step = Math.hypot(radius(t1) * Math.cos(t1) - radius(t0) * Math.cos(t0), radius(t1) * Math.sin(t1) - radius(t0) * Math.sin(t0));
    if (length + step >= target) return t0 + ((target - length) / step) * (t1 - t0);
    length += step;
  }
  return 2 * Math.PI;
}

function insidePolygon(polygon: number[], x: number, y: number): boolean {
  let inside = false;
  const n = polygon.length / 2;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = polygon[2 * i];
    const yi = polygon[2 * i + 1];
    const xj = polygon[2 * j];
    const yj = polygon[2 * j + 1];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Fills `neighbors` from shared edges (−1 on the boundary). */
function withNeighbors(vertices: Float64Array, triangles: Uint32Array): TriMesh {
  const neighbors = new Int32Array(triangles.length).fill(-1);
  const edges = new Map<number, number>();
  const n = vertices.length / 2;
  for (let h = 0; h < triangles.length; h++) {
    const a = triangles[h];
    const b = triangles[h % 3 === 2 ? h - 2 : h + 1];
    const twin = edges.get(b * n + a);
    if (twin !== undefined) {
      neighbors[h] = Math.floor(twin / 3);
      neighbors[twin] = Math.floor(h / 3);
    } else edges.set(a * n + b, h);
  }
  return { vertices, triangles, neighbors };
}

/** Signed areas (cross product (b−a)×(c−a) / 2) of every triangle for the given positions. */
export function signedAreas(vertices: Float64Array, triangles: Uint32Array): Float64Array {
  const out = new Float64Array(triangles.length / 3);
  for (let t = 0; t < out.length; t++) {
    const a = triangles[3 * t];
    const b = triangles[3 * t + 1];
    const c = triangles[3 * t + 2];
    out[t] = 0.5 * ((vertices[2 * b] - vertices[2 * a]) * (vertices[2 * c + 1] - vertices[2 * a + 1]) - (vertices[2 * b + 1] - vertices[2 * a + 1]) * (vertices[2 * c] - vertices[2 * a]));
  }
  return out;
}
