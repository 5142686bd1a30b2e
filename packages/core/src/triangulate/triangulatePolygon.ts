import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { Contour, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';

/**
 * Constrained Delaunay triangulation of a simple polygon, with the polygon's own points as the only
 * vertices (no Steiner points): the paper's step 2 (Teddy's CDT).
 *
 * Every contour edge is constrained (delaunator + Constrainautor), then only the triangles inside the
 * polygon are kept: a flood from the inner side of the contour edges that never crosses a contour edge,
 * so no point-in-polygon test or epsilon is involved. Either orientation of the polygon is accepted.
 * @param polygon A simple polygon (`points` = `[x0, y0, ...]`, image pixels, no repeated closing point),
 *   without duplicate points or points lying on another edge, as `simplifyContour` makes.
 * @returns A `TriMesh` whose `vertices` are a copy of `polygon.points` (same ids), whose triangles are
 *   counter-clockwise on screen (`orient` > 0, delaunator's order), and whose `neighbors` are `-1`
 *   exactly on contour edges (the edges joining consecutive polygon points).
 * @throws HoneError `TOO_FEW_POINTS` (fewer than 3 points), `BAD_COORDINATES` (NaN or infinite),
 *   `TRIANGULATION_FAILED` (all points collinear, duplicate points, crossing or touching edges).
 * @example const mesh = triangulatePolygon({ points: new Float64Array([0, 0, 4, 0, 4, 3, 0, 3]) }); // 2 triangles
 */
export function triangulatePolygon(polygon: Contour): TriMesh {
  const coords = polygon.points;
  const n = coords.length >> 1;
  checkInput(coords, n);
  const del = new Delaunator(coords);
  if (del.triangles.length === 0) {
    throw new HoneError('TRIANGULATION_FAILED', `all ${n} polygon points are collinear: the polygon has no area`);
  }
  constrainContour(del, n);
  const inside = floodInside(del.triangles, del.halfedges, n, polygonSignedArea(coords, n) < 0);
  return compactMesh(coords, del.triangles, del.halfedges, inside, n);
}

function checkInput(coords: Float64Array, n: number): void {
  if (n < 3 || coords.length % 2 !== 0) {
    throw new HoneError('TOO_FEW_POINTS', `a polygon needs at least 3 points, got ${coords.length / 2}`);
  }
  for (let i = 0; i < coords.length; i++) {
    if (!Number.isFinite(coords[i])) {
      throw new HoneError('BAD_COORDINATES', `polygon point ${i >> 1} has a NaN or infinite coordinate`);
    }
  }
}

/** Constrains every edge i → i + 1 (mod n); turns Constrainautor's exceptions into our error. */
function constrainContour(del: Delaunator<ArrayLike<number>>, n: number): void {
  let i = 0;
  try {
    const con = new Constrainautor(del);
    for (; i < n; i++) con.constrainOne(i, i + 1 === n ? 0 : i + 1);
    // No exact `delaunify` pass afterwards: delaunator's in-circle test is floating-point, so on
    // near-cocircular points (sampled arcs) an edge may be Delaunay only up to rounding. An exact pass
    // costs 0.3–0.9 ms on 500–1000 points (exact arithmetic on cocircular runs) and changes nothing
    // that matters to the chordal axis.
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    throw new HoneError('TRIANGULATION_FAILED', `cannot constrain polygon edge ${i}–${(i + 1) % n}: ${explain(why)}`);
  }
}

function explain(message: string): string {
  if (message.includes('not triangulated')) return 'the polygon has a duplicate point';
  if (message.includes('intersects already constrained')) return 'the polygon crosses itself';
  if (message.includes('intersects point')) return 'a polygon point lies on this edge';
  return `the polygon is not simple (${message})`;
}

/** True when the half-edge e joins two consecutive polygon points (in either direction). */
function isContourEdge(triangles: Uint32Array, e: number, n: number): boolean {
  const a = triangles[e];
  const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
  const d = b - a;
  return d === 1 || d === -1 || d === n - 1 || d === 1 - n;
}

/**
 * Marks the triangles inside the polygon (1) and outside it (2).
 *
 * Delaunator's triangles lie on the right of their half-edges in raw y-down coordinates (math sense),
 * so the triangle holding the half-edge i → i + 1 is inside exactly when the polygon's signed area is
 * negative (`forwardInside`). Seeds are those triangles; the flood never crosses a contour edge.
 */
function floodInside(triangles: Uint32Array, halfedges: Int32Array, n: number, forwardInside: boolean): Uint8Array {
  const count = triangles.length / 3;
  const side = new Uint8Array(count);
  const stack = new Int32Array(count);
  let top = 0;
  for (let e = 0; e < triangles.length; e++) {
    if (!isContourEdge(triangles, e, n)) continue;
    const a = triangles[e];
    const forward = triangles[e % 3 === 2 ? e - 2 : e + 1] === (a + 1 === n ? 0 : a + 1);
    const t = (e / 3) | 0;
    const mark = forward === forwardInside ? 1 : 2;
    if (side[t] !== 0 && side[t] !== mark) throw notSimple();
    if (side[t] === 0 && mark === 1) stack[top++] = t;
    side[t] = mark;
  }
  while (top > 0) {
    const t = stack[--top];
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      const twin = halfedges[e];
      if (twin < 0 || isContourEdge(triangles, e, n)) continue;
      const u = (twin / 3) | 0;
      if (side[u] === 2) throw notSimple();
      if (side[u] === 0) {
        side[u] = 1;
        stack[top++] = u;
      }
    }
  }
  return side;
}

function notSimple(): HoneError {
  return new HoneError('TRIANGULATION_FAILED', 'the polygon is not simple: its inside and outside meet across a non-contour edge');
}

/** Copies the inside triangles into a fresh TriMesh, renumbering them and their neighbours. */
function compactMesh(coords: Float64Array, triangles: Uint32Array, halfedges: Int32Array, side: Uint8Array, n: number): TriMesh {
  const count = side.length;
  const newId = new Int32Array(count);
  let kept = 0;
  for (let t = 0; t < count; t++) newId[t] = side[t] === 1 ? kept++ : -1;
  const outTriangles = new Uint32Array(3 * kept);
  const outNeighbors = new Int32Array(3 * kept);
  for (let t = 0; t < count; t++) {
    const id = newId[t];
    if (id < 0) continue;
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      outTriangles[3 * id + k] = triangles[e];
      const twin = halfedges[e];
      outNeighbors[3 * id + k] = twin < 0 || isContourEdge(triangles, e, n) ? -1 : newId[(twin / 3) | 0];
    }
  }
  return { vertices: coords.slice(), triangles: outTriangles, neighbors: outNeighbors };
}

function polygonSignedArea(coords: Float64Array, n: number): number {
  let sum = 0;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    sum += (coords[2 * j] - coords[2 * i]) * (coords[2 * j + 1] + coords[2 * i + 1]);
  }
  return sum / 2;
}
