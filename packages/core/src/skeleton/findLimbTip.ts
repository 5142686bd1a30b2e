import type { ChordalAxis, TriMesh } from '../types.ts';
import { chordOfVertex } from './chordOfVertex.ts';
import { floodTriangles } from './floodTriangles.ts';

export type { FloodScratch } from './floodTriangles.ts';
import type { FloodScratch } from './floodTriangles.ts';

/** Where a limb's outline ends: a contour vertex and a triangle holding it. */
export interface LimbTip {
  /** The tip, image pixels. */
  readonly x: number;
  readonly y: number;
  /** The tip's mesh vertex id (an outline vertex). */
  readonly vertex: number;
  /** A triangle of the terminal region with the tip as a corner. */
  readonly triangle: number;
  /** The triangle just beyond the end's chord, on the side away from the body (the terminal region's first). */
  readonly sideTriangle: number;
  /** The limb's end direction (unit vector) that the tip is farthest along. */
  readonly dx: number;
  readonly dy: number;
  /** How many triangles the terminal region has: they are `scratch.stack[0 .. regionCount)` until the next flood. */
  readonly regionCount: number;
}

/**
 * The tip of the limb whose axis ends at `path[path.length - 1]`: the contour vertex of the terminal region
 * farthest along the limb's end direction, or null when the end is no chord midpoint.
 *
 * After Teddy's pruning the axis stops at the midpoint of the chord where absorption stopped, up to one
 * limb radius short of the outline. The terminal region is everything beyond that chord on the side away
 * from the previous axis vertex (a subtree of the triangle adjacency). The end direction runs from the axis
 * point about one local width back along the path to the end; the tip maximises the projection on it.
 *
 * @param axis The chordal axis.
 * @param mesh The contour CDT the axis was built on.
 * @param path Axis vertex ids of a terminal branch, ending at the end vertex.
 * @param scratch Flood arrays sized to the mesh's triangle count.
 * @example findLimbTip(axis, mesh, [4, 5, 6], scratch) // { x: 12, y: 40, vertex: 17, triangle: 3, sideTriangle: 2, dx: 0, dy: 1, regionCount: 5 }
 */
export function findLimbTip(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], scratch: FloodScratch): LimbTip | null {
  if (path.length < 2) return null;
  const region = terminalRegion(axis, mesh, path);
  if (region === null) return null;
  const { start, blocked, dx, dy } = region;
  const { vertices, triangles, neighbors } = mesh;
  const count = blocked === -2 ? single(start, scratch) : floodTriangles(neighbors, start, blocked, scratch);
  const end = path[path.length - 1];
  const ex = axis.vertices[2 * end];
  const ey = axis.vertices[2 * end + 1];
  let best = -1;
  let bestTriangle = start;
  let bestDot = -Infinity;
  for (let i = 0; i < count; i++) {
    const r = scratch.stack[i];
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * r + k];
      const dot = (vertices[2 * v] - ex) * dx + (vertices[2 * v + 1] - ey) * dy;
      if (dot <= bestDot) continue;
      bestDot = dot;
      best = v;
      bestTriangle = r;
    }
  }
  if (best < 0) return null;
  return { x: vertices[2 * best], y: vertices[2 * best + 1], vertex: best, triangle: bestTriangle, sideTriangle: start, dx, dy, regionCount: count };
}

/**
 * The first triangle of the terminal region, the triangle it must not flood into (-2: the region is that one
 * triangle), and the end direction. An end at a chord midpoint: the side of the chord away from the previous
 * axis vertex. An end at a triangle's centre (a junction whose other branches Teddy pruned): that triangle and
 * what lies beyond it away from the previous axis vertex's edge.
 */
function terminalRegion(axis: ChordalAxis, mesh: TriMesh, path: readonly number[]) {
  const { vertices, triangles, neighbors } = mesh;
  const end = path[path.length - 1];
  const previous = path[path.length - 2];
  const chord = chordOfVertex(axis, mesh, end);
  if (chord === null) {
    const t = axis.vertexTriangles[end];
    if (t < 0 || 3 * t + 2 >= triangles.length) return null;
    const back = chordOfVertex(axis, mesh, previous, t);
    const [dx, dy] = endDirection(axis, path, vertices, triangles[3 * t], triangles[3 * t + 1], 0);
    return { start: t, blocked: back === null ? -2 : neighbors[3 * t + back.edge], dx, dy };
  }
  const t = chord.triangle;
  const a = triangles[3 * t + chord.edge];
  const b = triangles[3 * t + ((chord.edge + 1) % 3)];
  const c = triangles[3 * t + ((chord.edge + 2) % 3)];
  const across = neighbors[3 * t + chord.edge];
  // The body-side triangle lies wholly on one side of the chord's line, the previous axis vertex with it.
  const sideOfC = side(vertices, a, b, vertices[2 * c], vertices[2 * c + 1]);
  const sideOfPrevious = side(vertices, a, b, axis.vertices[2 * previous], axis.vertices[2 * previous + 1]);
  const bodyIsT = sideOfPrevious === 0 || sideOfPrevious === sideOfC;
  const start = bodyIsT ? across : t;
  if (start < 0) return null;
  const [dx, dy] = endDirection(axis, path, vertices, a, b, bodyIsT ? -sideOfC : sideOfC);
  return { start, blocked: bodyIsT ? t : across, dx, dy };
}

function single(t: number, scratch: FloodScratch): number {
  scratch.stack[0] = t;
  return 1;
}

/** Sign (-1, 0, 1) of point (x, y) relative to the directed line through mesh vertices a → b. */
function side(vertices: Float64Array, a: number, b: number, x: number, y: number): number {
  const ax = vertices[2 * a];
  const ay = vertices[2 * a + 1];
  return Math.sign((vertices[2 * b] - ax) * (y - ay) - (vertices[2 * b + 1] - ay) * (x - ax));
}

/**
 * Unit direction from the axis point one local width back along the path to the end; the chord's normal
 * towards the terminal region (`regionSide` relative to a → b) when the path gives none.
 */
function endDirection(
  axis: ChordalAxis,
  path: readonly number[],
  vertices: Float64Array,
  a: number,
  b: number,
  regionSide: number,
): [number, number] {
  const p = axis.vertices;
  const end = path[path.length - 1];
  const reach = Math.max(axis.vertexWidths[end], 0);
  let i = path.length - 2;
  while (i > 0 && len(p[2 * path[i]] - p[2 * end], p[2 * path[i] + 1] - p[2 * end + 1]) < reach) i--;
  let dx = p[2 * end] - p[2 * path[i]];
  let dy = p[2 * end + 1] - p[2 * path[i] + 1];
  let length = len(dx, dy);
  if (length === 0) {
    // Normal of a → b pointing to the region's side: (-ey, ex) lies on the positive side in this cross convention.
    const ex = vertices[2 * b] - vertices[2 * a];
    const ey = vertices[2 * b + 1] - vertices[2 * a + 1];
    dx = -ey * regionSide;
    dy = ex * regionSide;
    length = len(dx, dy) || 1;
  }
  return [dx / length, dy / length];
}

/** Length of (x, y); cheaper than Math.hypot in hot loops. */
function len(x: number, y: number): number {
  return Math.sqrt(x * x + y * y);
}
