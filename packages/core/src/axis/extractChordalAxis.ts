import type { ChordalAxis, ClassifiedMesh } from '../types.ts';
import { TriangleClass } from '../types.ts';

/** Options of `extractChordalAxis`. */
export interface ChordalAxisOptions {
  /** Teddy's pruning of insignificant branches by the semicircle test. Default true. */
  readonly prune?: boolean;
}

/**
 * Teddy's chordal axis of a classified contour CDT (Igarashi et al. 1999, §5.1): the paper's step 2.
 *
 * The axis joins the midpoints of the two interior edges of every sleeve triangle, and the centroid of
 * every junction triangle to the midpoints of its three edges; terminal triangles add nothing, so the
 * raw axis (`prune: false`) starts at a terminal's interior-edge midpoint (not at its apex, as Prasad's
 * variant would). Pruning, from each terminal triangle: absorb the triangle across the current interior
 * edge while every absorbed contour vertex lies on or inside the circle whose diameter is that edge.
 * When a vertex falls outside, the limb ends at that edge's midpoint; when the next triangle is a
 * junction, the whole branch goes and the junction's centre no longer connects that way (it stays a
 * vertex, of degree 2, 1 or even 0). Teddy re-fans the absorbed triangles from the stopping point; that
 * matters for Teddy's 3D mesh only, so the mesh (and `mesh` given here) stays the CDT.
 *
 * Special cases. A lone triangle gives one vertex, its centroid. Without junction triangles (a sausage:
 * two terminals and a chain of sleeves) both ends are pruned along the one chain; if the two absorptions
 * overlap, the axis is the single midpoint of the longest interior edge in the overlap. Adjacent
 * junctions share the midpoint of their common edge. For a polygon without holes the result is a tree.
 *
 * Holes (a mesh whose triangle adjacency has cycles, from `triangulatePolygon(polygon, holes)`): hole edges
 * are contour edges like any other, so classes and pruning are unchanged; the axis then has one cycle around
 * each hole (pruning starts at terminals only, and a branch leading to a hole always meets a junction first).
 * A mesh of sleeves only (an annulus: no terminal, no junction) gives the closed ring of its chord midpoints.
 * @param mesh A classified contour CDT (e.g. `classifyTriangles(triangulatePolygon(polygon))`).
 * @returns The axis: `vertices` `[x0, y0, ...]` in image pixels; `edges` `[i0, j0, ...]`;
 *   `vertexTriangles`: a junction centre's own triangle, an edge midpoint's triangle on the side the axis
 *   continues into (for a limb end: the body side); `vertexWidths`: a midpoint's chord length, a junction
 *   centre's (or lone triangle's) mean edge length, in pixels. Vertices shared by two triangles appear once.
 * @example const axis = extractChordalAxis(classifyTriangles(triangulatePolygon(polygon)));
 */
export function extractChordalAxis(mesh: ClassifiedMesh, options: ChordalAxisOptions = {}): ChordalAxis {
  const prune = options.prune ?? true;
  const count = mesh.triangles.length / 3;
  const out = newAxisBuilder(mesh, count);
  if (count === 0) return finish(out);
  if (count === 1) {
    addCentroid(out, 0);
    return finish(out);
  }
  const twin = twinHalfEdges(mesh, count);
  let junctions = 0;
  let terminals = 0;
  for (let t = 0; t < count; t++) {
    if (mesh.classes[t] === TriangleClass.junction) junctions++;
    else if (mesh.classes[t] === TriangleClass.terminal) terminals++;
  }
  if (junctions === 0 && terminals === 0) {
    // A ring of sleeves around one hole (an annulus): the axis is the closed ring of chord midpoints; no end to prune from.
    emitTriangles(out, twin, new Uint8Array(count), new Uint8Array(3 * count));
    return finish(out);
  }
  if (junctions === 0) {
    pathAxis(out, twin, prune);
    return finish(out);
  }
  const removed = new Uint8Array(count);
  const cut = new Uint8Array(3 * count);
  if (prune) pruneBranches(mesh, twin, removed, cut);
  emitTriangles(out, twin, removed, cut);
  return finish(out);
}

/** The growing output, with the per-half-edge map that makes a shared edge's midpoint one vertex. */
interface AxisBuilder {
  readonly mesh: ClassifiedMesh;
  readonly vertices: Float64Array;
  readonly vertexTriangles: Int32Array;
  readonly vertexWidths: Float64Array;
  readonly edges: Uint32Array;
  /** Per half-edge of the mesh, the axis vertex at its midpoint, or -1. */
  readonly edgeVertex: Int32Array;
  vertexCount: number;
  edgeCount: number;
}

function newAxisBuilder(mesh: ClassifiedMesh, count: number): AxisBuilder {
  // At most count - 1 interior-edge midpoints plus one centre per triangle; at most 3 edges per triangle.
  const maxVertices = 2 * count + 1;
  return {
    mesh,
    vertices: new Float64Array(2 * maxVertices),
    vertexTriangles: new Int32Array(maxVertices),
    vertexWidths: new Float64Array(maxVertices),
    edges: new Uint32Array(6 * count),
    edgeVertex: new Int32Array(3 * count).fill(-1),
    vertexCount: 0,
    edgeCount: 0,
  };
}

function finish(out: AxisBuilder): ChordalAxis {
  return {
    vertices: out.vertices.slice(0, 2 * out.vertexCount),
    edges: out.edges.slice(0, 2 * out.edgeCount),
    vertexTriangles: out.vertexTriangles.slice(0, out.vertexCount),
    vertexWidths: out.vertexWidths.slice(0, out.vertexCount),
  };
}

function addVertex(out: AxisBuilder, x: number, y: number, triangle: number, width: number): number {
  const v = out.vertexCount++;
  out.vertices[2 * v] = x;
  out.vertices[2 * v + 1] = y;
  out.vertexTriangles[v] = triangle;
  out.vertexWidths[v] = width;
  return v;
}

function addEdge(out: AxisBuilder, a: number, b: number): void {
  out.edges[2 * out.edgeCount] = a;
  out.edges[2 * out.edgeCount + 1] = b;
  out.edgeCount++;
}

/** The axis vertex at the midpoint of half-edge h (and of its twin), created on first use with triangle t. */
function midpointVertex(out: AxisBuilder, twin: Int32Array, h: number, t: number): number {
  const known = out.edgeVertex[h];
  if (known >= 0) return known;
  const { vertices: p, triangles } = out.mesh;
  const a = 2 * triangles[h];
  const b = 2 * triangles[nextHalfEdge(h)];
  const v = addVertex(out, (p[a] + p[b]) / 2, (p[a + 1] + p[b + 1]) / 2, t, Math.hypot(p[b] - p[a], p[b + 1] - p[a + 1]));
  out.edgeVertex[h] = v;
  if (twin[h] >= 0) out.edgeVertex[twin[h]] = v;
  return v;
}

/** Adds triangle t's centroid, its width being the mean of its three edge lengths. */
function addCentroid(out: AxisBuilder, t: number): number {
  const { vertices: p, triangles } = out.mesh;
  const a = 2 * triangles[3 * t];
  const b = 2 * triangles[3 * t + 1];
  const c = 2 * triangles[3 * t + 2];
  const width = (Math.hypot(p[b] - p[a], p[b + 1] - p[a + 1]) + Math.hypot(p[c] - p[b], p[c + 1] - p[b + 1]) + Math.hypot(p[a] - p[c], p[a + 1] - p[c + 1])) / 3;
  return addVertex(out, (p[a] + p[b] + p[c]) / 3, (p[a + 1] + p[b + 1] + p[c + 1]) / 3, t, width);
}

function nextHalfEdge(h: number): number {
  return h % 3 === 2 ? h - 2 : h + 1;
}

function prevHalfEdge(h: number): number {
  return h % 3 === 0 ? h + 2 : h - 1;
}

/** Per half-edge 3t + k, the half-edge of the neighbouring triangle across the same edge, or -1 on the contour. */
function twinHalfEdges(mesh: ClassifiedMesh, count: number): Int32Array {
  const { neighbors } = mesh;
  const twin = new Int32Array(3 * count).fill(-1);
  for (let h = 0; h < 3 * count; h++) {
    const u = neighbors[h];
    if (u < 0 || twin[h] >= 0) continue;
    const t = (h / 3) | 0;
    for (let f = 3 * u; f < 3 * u + 3; f++) {
      if (neighbors[f] === t) {
        twin[h] = f;
        twin[f] = h;
        break;
      }
    }
  }
  return twin;
}

/** The interior half-edge of triangle t other than `except` (-1 for none), or -1 when there is none. */
function otherInteriorEdge(neighbors: Int32Array, t: number, except: number): number {
  for (let h = 3 * t; h < 3 * t + 3; h++) if (neighbors[h] >= 0 && h !== except) return h;
  return -1;
}

/**
 * Teddy's semicircle test: all `length` region vertices on or inside the circle whose diameter is the
 * edge of half-edge h; a point v is inside exactly when (v - a)·(v - b) <= 0 (the angle a v b is not acute).
 * The newest vertices are tested first: they are the farthest from the previous chord.
 */
function regionInDiametralCircle(mesh: ClassifiedMesh, region: Uint32Array, length: number, h: number): boolean {
  const { vertices: p, triangles } = mesh;
  const ax = p[2 * triangles[h]];
  const ay = p[2 * triangles[h] + 1];
  const bx = p[2 * triangles[nextHalfEdge(h)]];
  const by = p[2 * triangles[nextHalfEdge(h)] + 1];
  for (let i = length - 1; i >= 0; i--) {
    const vx = p[2 * region[i]];
    const vy = p[2 * region[i] + 1];
    if ((vx - ax) * (vx - bx) + (vy - ay) * (vy - by) > 0) return false;
  }
  return true;
}

/**
 * Prunes every terminal branch of a mesh with at least one junction: marks absorbed triangles in
 * `removed` and, when a branch is absorbed up to a junction, the junction's half-edge towards it in `cut`.
 *
 *   terminal  sleeve  sleeve | junction      absorbed while the region fits the circle on the
 *      /\------/\------/\    |   /\          current chord; stop when a vertex leaves it (the
 *     /__\----/__\----/__\---|--/__\         limb ends at that chord's midpoint) or at a junction
 */
function pruneBranches(mesh: ClassifiedMesh, twin: Int32Array, removed: Uint8Array, cut: Uint8Array): void {
  const { triangles, neighbors, classes } = mesh;
  const region = new Uint32Array(mesh.vertices.length >> 1);
  for (let t = 0; t < classes.length; t++) {
    if (classes[t] !== TriangleClass.terminal) continue;
    let h = otherInteriorEdge(neighbors, t, -1);
    region[0] = triangles[3 * t];
    region[1] = triangles[3 * t + 1];
    region[2] = triangles[3 * t + 2];
    let length = 3;
    removed[t] = 1;
    while (regionInDiametralCircle(mesh, region, length, h)) {
      const u = neighbors[h];
      const entry = twin[h];
      if (classes[u] === TriangleClass.junction) {
        cut[entry] = 1;
        break;
      }
      // A sleeve (a terminal cannot follow: a chain of sleeves from a terminal to a terminal is the whole mesh, which has a junction).
      removed[u] = 1;
      region[length++] = triangles[prevHalfEdge(entry)];
      h = otherInteriorEdge(neighbors, u, entry);
    }
  }
}

/** Emits the axis of every triangle left: a sleeve's two midpoints, a junction's centre to its midpoints. */
function emitTriangles(out: AxisBuilder, twin: Int32Array, removed: Uint8Array, cut: Uint8Array): void {
  const { neighbors, classes } = out.mesh;
  for (let t = 0; t < classes.length; t++) {
    if (removed[t]) continue;
    if (classes[t] === TriangleClass.sleeve) {
      const h1 = otherInteriorEdge(neighbors, t, -1);
      const h2 = otherInteriorEdge(neighbors, t, h1);
      addEdge(out, midpointVertex(out, twin, h1, t), midpointVertex(out, twin, h2, t));
    } else if (classes[t] === TriangleClass.junction) {
      const centre = addCentroid(out, t);
      for (let h = 3 * t; h < 3 * t + 3; h++) {
        if (!cut[h]) addEdge(out, centre, midpointVertex(out, twin, h, t));
      }
    }
  }
}

/**
 * The axis of a mesh without junctions: its triangles form one chain from a terminal to the other,
 * and its axis is the path through the midpoints of the chain's interior edges, pruned from both ends.
 */
function pathAxis(out: AxisBuilder, twin: Int32Array, prune: boolean): void {
  const { neighbors, classes } = out.mesh;
  const count = classes.length;
  const chain = new Int32Array(count);
  const chords = new Int32Array(count - 1);
  let t = 0;
  while (classes[t] !== TriangleClass.terminal) t++;
  let h = otherInteriorEdge(neighbors, t, -1);
  for (let i = 0; ; i++) {
    chain[i] = t;
    if (i === count - 1) break;
    chords[i] = h;
    t = neighbors[h];
    h = otherInteriorEdge(neighbors, t, twin[h]);
  }
  const last = count - 2;
  const first = prune ? sweepForward(out.mesh, twin, chain, chords) : 0;
  const end = prune ? sweepBackward(out.mesh, chain, chords) : last;
  if (first <= end) {
    let previous = -1;
    for (let i = first; i <= end; i++) {
      const v = midpointVertex(out, twin, chords[i], i < end ? chain[i + 1] : chain[i]);
      if (previous >= 0) addEdge(out, previous, v);
      previous = v;
    }
    return;
  }
  // Both absorptions overlap: keep one point, the midpoint of the widest chord they both passed.
  let best = Math.max(end, 0);
  for (let i = best + 1; i <= Math.min(first, last); i++) if (chordLength(out.mesh, chords[i]) > chordLength(out.mesh, chords[best])) best = i;
  midpointVertex(out, twin, chords[best], chain[best]);
}

/** Index of the first chord where absorption from chain[0] stops, or chords.length when it never does. */
function sweepForward(mesh: ClassifiedMesh, twin: Int32Array, chain: Int32Array, chords: Int32Array): number {
  const { triangles } = mesh;
  const region = new Uint32Array(chain.length + 2);
  region.set(triangles.subarray(3 * chain[0], 3 * chain[0] + 3));
  for (let i = 0; i < chords.length; i++) {
    if (!regionInDiametralCircle(mesh, region, i + 3, chords[i])) return i;
    region[i + 3] = triangles[prevHalfEdge(twin[chords[i]])];
  }
  return chords.length;
}

/** Index of the last chord where absorption from the chain's other end stops, or -1 when it never does. */
function sweepBackward(mesh: ClassifiedMesh, chain: Int32Array, chords: Int32Array): number {
  const { triangles } = mesh;
  const region = new Uint32Array(chain.length + 2);
  const lastTriangle = chain[chain.length - 1];
  region.set(triangles.subarray(3 * lastTriangle, 3 * lastTriangle + 3));
  for (let i = chords.length - 1, length = 3; i >= 0; i--, length++) {
    if (!regionInDiametralCircle(mesh, region, length, chords[i])) return i;
    region[length] = triangles[prevHalfEdge(chords[i])];
  }
  return -1;
}

function chordLength(mesh: ClassifiedMesh, h: number): number {
  const { vertices: p, triangles } = mesh;
  const a = 2 * triangles[h];
  const b = 2 * triangles[nextHalfEdge(h)];
  return Math.hypot(p[b] - p[a], p[b + 1] - p[a + 1]);
}
