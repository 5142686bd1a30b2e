import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { Contour, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';

/**
 * Constrained Delaunay triangulation of a simple polygon, optionally with holes, with the polygon's and
 * holes' own points as the only vertices (no Steiner points): the paper's step 2 (Teddy's CDT).
 *
 * Every contour edge (of the outer ring and of every hole ring) is constrained (delaunator +
 * Constrainautor), then only the triangles inside the polygon and outside every hole are kept: a flood
 * from the inner side of the contour edges that never crosses a contour edge, so no point-in-polygon
 * test or epsilon is involved. Either orientation of each ring is accepted. Without holes the dual graph
 * of the result is a tree (triangles = points − 2); each hole adds a cycle (triangles = points − 2 + 2·holes).
 * @param polygon A simple polygon (`points` = `[x0, y0, ...]`, image pixels, no repeated closing point),
 *   without duplicate points or points lying on another edge, as `simplifyContour` makes.
 * @param holes Hole polygons strictly inside `polygon`, pairwise disjoint, sharing no point with it or each
 *   other (same layout). Default none.
 * @returns A `TriMesh` whose `vertices` are a copy of `polygon.points` followed by each hole's points in
 *   order (ids: outer points 0 … n−1, then hole 0's, hole 1's, …), whose triangles are counter-clockwise
 *   on screen (`orient` > 0, delaunator's order), and whose `neighbors` are `-1` exactly on contour edges
 *   (the edges joining consecutive points of one ring, outer or hole).
 * @throws HoneError `TOO_FEW_POINTS` (fewer than 3 points in a ring), `BAD_COORDINATES` (NaN or infinite),
 *   `TRIANGULATION_FAILED` (all points collinear, duplicate points, crossing or touching edges, a hole
 *   outside the polygon or overlapping another).
 * @example const mesh = triangulatePolygon({ points: new Float64Array([0, 0, 4, 0, 4, 3, 0, 3]) }); // 2 triangles
 */
export function triangulatePolygon(polygon: Contour, holes: readonly Contour[] = []): TriMesh {
  if (holes.length > 0) return triangulateWithHoles(polygon, holes);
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

/** The rings of a polygon with holes: per vertex, the next vertex of its ring and which side is inside. */
interface Rings {
  readonly coords: Float64Array;
  /** Per vertex id, the next vertex id along its ring. */
  readonly next: Int32Array;
  /** Per vertex id, 1 when the triangle on the right of the half-edge v → next[v] (delaunator's side) is inside. */
  readonly forwardInside: Uint8Array;
}

/** The hole case of `triangulatePolygon`: all rings constrained, the flood seeded ring by ring. */
function triangulateWithHoles(polygon: Contour, holes: readonly Contour[]): TriMesh {
  const rings = joinRings(polygon, holes);
  const { coords, next } = rings;
  const del = new Delaunator(coords);
  if (del.triangles.length === 0) throw new HoneError('TRIANGULATION_FAILED', 'all polygon points are collinear: the polygon has no area');
  let v = 0;
  try {
    const con = new Constrainautor(del);
    for (; v < next.length; v++) con.constrainOne(v, next[v]);
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    throw new HoneError('TRIANGULATION_FAILED', `cannot constrain ${ringName(polygon, holes, v)} edge ${v}–${next[v]}: ${explain(why)}`);
  }
  const side = floodInsideRings(del.triangles, del.halfedges, rings);
  return compactMeshRings(coords, del.triangles, del.halfedges, side, next);
}

/** Concatenates the outer ring and the holes into one point list with ring links, checking each ring. */
function joinRings(polygon: Contour, holes: readonly Contour[]): Rings {
  let total = polygon.points.length;
  for (const hole of holes) total += hole.points.length;
  const coords = new Float64Array(total);
  const next = new Int32Array(total >> 1);
  const forwardInside = new Uint8Array(total >> 1);
  let offset = 0;
  [polygon, ...holes].forEach((ring, r) => {
    const n = ring.points.length >> 1;
    checkInput(ring.points, n);
    coords.set(ring.points, 2 * offset);
    // Inside the domain is inside the outer ring and outside each hole ring.
    const inside = (polygonSignedArea(ring.points, n) < 0) !== r > 0 ? 1 : 0;
    for (let i = 0; i < n; i++) {
      next[offset + i] = offset + (i + 1 === n ? 0 : i + 1);
      forwardInside[offset + i] = inside;
    }
    offset += n;
  });
  return { coords, next, forwardInside };
}

function ringName(polygon: Contour, holes: readonly Contour[], v: number): string {
  let start = polygon.points.length >> 1;
  if (v < start) return 'polygon';
  for (let h = 0; h < holes.length; h++) {
    start += holes[h].points.length >> 1;
    if (v < start) return `hole ${h}`;
  }
  return 'polygon';
}

function isRingEdge(triangles: Uint32Array, e: number, next: Int32Array): boolean {
  const a = triangles[e];
  const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
  return next[a] === b || next[b] === a;
}

/** `floodInside` for several rings: seeds on every ring edge's inner side, never crossing a ring edge. */
function floodInsideRings(triangles: Uint32Array, halfedges: Int32Array, rings: Rings): Uint8Array {
  const { next, forwardInside } = rings;
  const count = triangles.length / 3;
  const side = new Uint8Array(count);
  const stack = new Int32Array(count);
  let top = 0;
  for (let e = 0; e < triangles.length; e++) {
    if (!isRingEdge(triangles, e, next)) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    const forward = next[a] === b;
    const t = (e / 3) | 0;
    const mark = (forward ? forwardInside[a] === 1 : forwardInside[b] === 0) ? 1 : 2;
    if (side[t] !== 0 && side[t] !== mark) throw notSimple();
    if (side[t] === 0 && mark === 1) stack[top++] = t;
    side[t] = mark;
  }
  while (top > 0) {
    const t = stack[--top];
    for (let k = 0; k < 3; k++) {
      const e = 3 * t + k;
      const twin = halfedges[e];
      if (twin < 0 || isRingEdge(triangles, e, next)) continue;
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

/** `compactMesh` for several rings. */
function compactMeshRings(coords: Float64Array, triangles: Uint32Array, halfedges: Int32Array, side: Uint8Array, next: Int32Array): TriMesh {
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
      outNeighbors[3 * id + k] = twin < 0 || isRingEdge(triangles, e, next) ? -1 : newId[(twin / 3) | 0];
    }
  }
  return { vertices: coords, triangles: outTriangles, neighbors: outNeighbors };
}
