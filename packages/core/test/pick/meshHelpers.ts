// Test-only mesh builders: a contour CDT of a polygon (delaunator + constrainautor), neighbours by edge
// matching, classes by contour-edge count, and a stick-figure polygon. Independent of the pipeline's code.
import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { ClassifiedMesh, TriMesh } from '../../src/types.ts';

/** Neighbour per triangle edge by matching vertex pairs; -1 where an edge is used by one triangle only. */
export function neighborsOf(triangles: Uint32Array): Int32Array {
  const neighbors = new Int32Array(triangles.length).fill(-1);
  const open = new Map<string, number>();
  for (let i = 0; i < triangles.length; i++) {
    const a = triangles[i];
    const b = triangles[i - (i % 3) + ((i + 1) % 3)];
    const twin = open.get(`${b},${a}`) ?? open.get(`${a},${b}`);
    if (twin === undefined) {
      open.set(`${a},${b}`, i);
    } else {
      neighbors[i] = Math.floor(twin / 3);
      neighbors[twin] = Math.floor(i / 3);
    }
  }
  return neighbors;
}

/** Classes by the count of contour (-1) edges: 2+ terminal, 1 sleeve, 0 junction. */
export function classesOf(neighbors: Int32Array): Uint8Array {
  const classes = new Uint8Array(neighbors.length / 3);
  for (let t = 0; t < classes.length; t++) {
    let onContour = 0;
    for (let k = 0; k < 3; k++) if (neighbors[3 * t + k] < 0) onContour++;
    classes[t] = onContour >= 2 ? 0 : onContour === 1 ? 1 : 2;
  }
  return classes;
}

/** A classified mesh from vertices and triangles (triangles re-wound to positive orientation in y-down). */
export function classify(vertices: Float64Array, triangles: Uint32Array): ClassifiedMesh {
  const tris = Uint32Array.from(triangles);
  for (let t = 0; t < tris.length; t += 3) {
    const [a, b, c] = [tris[t], tris[t + 1], tris[t + 2]];
    const cross = (vertices[2 * b] - vertices[2 * a]) * (vertices[2 * c + 1] - vertices[2 * a + 1])
      - (vertices[2 * b + 1] - vertices[2 * a + 1]) * (vertices[2 * c] - vertices[2 * a]);
    if (cross < 0) { tris[t + 1] = c; tris[t + 2] = b; }
  }
  const neighbors = neighborsOf(tris);
  return { vertices, triangles: tris, neighbors, classes: classesOf(neighbors) };
}

/** Resamples a closed polygon `[[x, y], ...]` so no edge is longer than `spacing`. */
export function resample(polygon: readonly (readonly [number, number])[], spacing: number): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i < polygon.length; i++) {
    const [ax, ay] = polygon[i];
    const [bx, by] = polygon[(i + 1) % polygon.length];
    const steps = Math.max(1, Math.ceil(Math.hypot(bx - ax, by - ay) / spacing));
    for (let s = 0; s < steps; s++) out.push([ax + ((bx - ax) * s) / steps, ay + ((by - ay) * s) / steps]);
  }
  return out;
}

/** Contour-only CDT of a simple polygon: Delaunay, contour edges constrained, outside triangles dropped. */
export function meshFromPolygon(polygon: readonly (readonly [number, number])[]): ClassifiedMesh {
  const flat = new Float64Array(polygon.flat());
  const delaunay = new Delaunator(flat);
  const constrainer = new Constrainautor(delaunay);
  for (let i = 0; i < polygon.length; i++) constrainer.constrainOne(i, (i + 1) % polygon.length);
  const kept: number[] = [];
  for (let t = 0; t < delaunay.triangles.length; t += 3) {
    const [a, b, c] = [delaunay.triangles[t], delaunay.triangles[t + 1], delaunay.triangles[t + 2]];
    const cx = (flat[2 * a] + flat[2 * b] + flat[2 * c]) / 3;
    const cy = (flat[2 * a + 1] + flat[2 * b + 1] + flat[2 * c + 1]) / 3;
    if (insidePolygon(polygon, cx, cy)) kept.push(a, b, c);
  }
  return classify(flat, new Uint32Array(kept));
}

/** Even-odd point-in-polygon test. */
export function insidePolygon(polygon: readonly (readonly [number, number])[], x: number, y: number): boolean {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i];
    const [xj, yj] = polygon[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Triangle centroid. */
export function centroid(mesh: TriMesh, t: number): [number, number] {
  const v = mesh.vertices;
  const [a, b, c] = [mesh.triangles[3 * t], mesh.triangles[3 * t + 1], mesh.triangles[3 * t + 2]];
  return [(v[2 * a] + v[2 * b] + v[2 * c]) / 3, (v[2 * a + 1] + v[2 * b + 1] + v[2 * c + 1]) / 3];
}

/**
 * A stick figure as one polygon (y down): head square, torso, arms out to the sides, legs apart.
 * Left hand near (22, 77), right hand near (178, 77), head top at y = 20, feet near y = 233.
 */
export const stickFigure: readonly [number, number][] = [
  [85, 20], [115, 20], [115, 55], [107, 55], [107, 70], [180, 70], [180, 84], [110, 84], [110, 150],
  [140, 230], [126, 236], [100, 168], [74, 236], [60, 230], [90, 150], [90, 84], [20, 84], [20, 70],
  [93, 70], [93, 55], [85, 55],
];

/** Triangles reachable from `seed` without entering `blocked` (breadth-first, for tests). */
export function componentOf(mesh: TriMesh, seed: number, blocked: number): Set<number> {
  const seen = new Set<number>([seed]);
  const queue = [seed];
  while (queue.length > 0) {
    const t = queue.shift()!;
    for (let k = 0; k < 3; k++) {
      const n = mesh.neighbors[3 * t + k];
      if (n >= 0 && n !== blocked && !seen.has(n)) { seen.add(n); queue.push(n); }
    }
  }
  return seen;
}
