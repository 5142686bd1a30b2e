import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { Contour, TriMesh } from '../types.ts';
import { HoneError } from '../errors.ts';
import { floodTriangles } from './floodTriangles.ts';
import { compactTriangles } from './compactTriangles.ts';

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
  // Without holes this is the one-ring case of the same steps (ring links i → i + 1 mod n).
  const rings = joinRings(polygon, holes);
  const { coords, next } = rings;
  const del = new Delaunator(coords);
  if (del.triangles.length === 0) {
    const count = holes.length === 0 ? ` ${next.length}` : '';
    throw new HoneError('TRIANGULATION_FAILED', `all${count} polygon points are collinear: the polygon has no area`);
  }
  constrainRings(del, polygon, holes, next);
  const wall = ringEdgeMask(del.triangles, next);
  const side = seedInside(del.triangles, wall, rings);
  if (!floodTriangles(del.halfedges, wall, side)) throw notSimple();
  return compactTriangles(coords, del.triangles, del.halfedges, wall, side, 1);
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

/** Constrains every ring edge v → next[v]; turns Constrainautor's exceptions into our error. */
function constrainRings(del: Delaunator<ArrayLike<number>>, polygon: Contour, holes: readonly Contour[], next: Int32Array): void {
  let v = 0;
  try {
    const con = new Constrainautor(del);
    for (; v < next.length; v++) con.constrainOne(v, next[v]);
    // No exact `delaunify` pass afterwards: delaunator's in-circle test is floating-point, so on
    // near-cocircular points (sampled arcs) an edge may be Delaunay only up to rounding. An exact pass
    // costs 0.3–0.9 ms on 500–1000 points (exact arithmetic on cocircular runs) and changes nothing
    // that matters to the chordal axis.
  } catch (error) {
    const why = error instanceof Error ? error.message : String(error);
    throw new HoneError('TRIANGULATION_FAILED', `cannot constrain ${ringName(polygon, holes, v)} edge ${v}–${next[v]}: ${explain(why)}`);
  }
}

function explain(message: string): string {
  if (message.includes('not triangulated')) return 'the polygon has a duplicate point';
  if (message.includes('intersects already constrained')) return 'the polygon crosses itself';
  if (message.includes('intersects point')) return 'a polygon point lies on this edge';
  return `the polygon is not simple (${message})`;
}

function notSimple(): HoneError {
  return new HoneError('TRIANGULATION_FAILED', 'the polygon is not simple: its inside and outside meet across a non-contour edge');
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
    // Delaunator's triangles lie on the right of their half-edges in raw y-down coordinates (math sense),
    // so the triangle holding the half-edge i → i + 1 is inside the outer ring exactly when its signed
    // area is negative; inside the domain is inside the outer ring and outside each hole ring.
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

/** Per half-edge, 1 when it joins two consecutive points of one ring (in either direction). */
function ringEdgeMask(triangles: Uint32Array, next: Int32Array): Uint8Array {
  const wall = new Uint8Array(triangles.length);
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    wall[e] = next[a] === b || next[b] === a ? 1 : 0;
  }
  return wall;
}

/**
 * Marks the triangles on the inner side of a ring edge (1) and on its outer side (2), for the flood;
 * a triangle on both sides means the rings are not simple.
 */
function seedInside(triangles: Uint32Array, wall: Uint8Array, rings: Rings): Uint8Array {
  const { next, forwardInside } = rings;
  const side = new Uint8Array(triangles.length / 3);
  for (let e = 0; e < triangles.length; e++) {
    if (!wall[e]) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    const forward = next[a] === b;
    const t = (e / 3) | 0;
    const mark = (forward ? forwardInside[a] === 1 : forwardInside[b] === 0) ? 1 : 2;
    if (side[t] !== 0 && side[t] !== mark) throw notSimple();
    side[t] = mark;
  }
  return side;
}
