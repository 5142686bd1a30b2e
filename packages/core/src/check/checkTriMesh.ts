import type { Contour, TriMesh } from '../types.ts';
import { orient } from '../math/orient.ts';

/**
 * Checks that a mesh is a valid contour triangulation of its polygon, tiling it exactly; returns the
 * problems found, an empty list when the mesh is fine.
 *
 * Checked: array lengths and ids; every triangle counter-clockwise on screen (`orient` > 0, so none
 * inverted or degenerate); adjacency symmetric (the neighbour across an edge holds the same edge,
 * reversed, and points back); no edge used by more than two triangles; every contour edge (joining
 * consecutive polygon points) is a triangle edge with a -1 neighbour and every -1 edge is a contour
 * edge; triangle areas sum to the polygon's area minus its holes' (relative tolerance 1e-9); the dual
 * graph is connected with triangles = points − 2 + 2·holes (a tree without holes, one independent cycle
 * per hole). With holes, contour edges join consecutive points of one ring (outer or hole) and the mesh's
 * vertices are the polygon's points followed by each hole's, as `triangulatePolygon` lays them out.
 * @param mesh The triangulation (vertices `[x0, y0, ...]` in image pixels, ids as in the polygon).
 * @param polygon The polygon it triangulates; by default the mesh's vertices not taken by holes, in order.
 * @param holes The hole polygons (same layout), in the order their points follow the polygon's. Default none.
 * @returns Human-readable problems, at most a few per kind.
 * @example expect(checkTriMesh(mesh, polygon)).toEqual([])
 */
export function checkTriMesh(mesh: TriMesh, polygon?: Contour, holes: readonly Contour[] = []): string[] {
  const problems: string[] = [];
  const { vertices, triangles, neighbors } = mesh;
  const n = vertices.length >> 1;
  const count = triangles.length / 3;
  if (triangles.length % 3 !== 0 || neighbors.length !== triangles.length) {
    return [`array lengths: ${triangles.length} triangle ids and ${neighbors.length} neighbours (want equal multiples of 3)`];
  }
  const ringLengths = holes.map((hole) => hole.points.length >> 1);
  const holePoints = ringLengths.reduce((sum, m) => sum + m, 0);
  const outerCount = polygon ? polygon.points.length >> 1 : n - holePoints;
  if (polygon && !samePoints(concat(polygon, holes), vertices)) problems.push('mesh vertices are not the polygon points');
  if (outerCount + holePoints !== n) return [...problems, `${n} mesh vertices for ${outerCount + holePoints} polygon and hole points`];
  const next = ringNext([outerCount, ...ringLengths]);
  for (let e = 0; e < triangles.length; e++) {
    if (triangles[e] >= n) return [`triangle ${(e / 3) | 0} uses vertex ${triangles[e]} of ${n}`];
    if (neighbors[e] < -1 || neighbors[e] >= count) return [`triangle ${(e / 3) | 0} has neighbour ${neighbors[e]} of ${count}`];
  }
  const limit = (what: string) => problems.filter((p) => p.startsWith(what)).length < 5;
  checkOrientation(mesh, problems, limit);
  checkAdjacency(mesh, next, problems, limit);
  checkEdgeUse(mesh, next, problems, limit);
  checkArea(mesh, polygon ? polygon.points : vertices.subarray(0, 2 * outerCount), holes, problems);
  checkDualGraph(mesh, holes.length, problems);
  return problems;
}

function concat(polygon: Contour, holes: readonly Contour[]): Float64Array {
  if (holes.length === 0) return polygon.points;
  const out = new Float64Array(polygon.points.length + holes.reduce((sum, h) => sum + h.points.length, 0));
  out.set(polygon.points);
  let offset = polygon.points.length;
  for (const hole of holes) {
    out.set(hole.points, offset);
    offset += hole.points.length;
  }
  return out;
}

/** Per vertex, the next vertex of its ring, the rings being consecutive id ranges of the given lengths. */
function ringNext(lengths: readonly number[]): Int32Array {
  const next = new Int32Array(lengths.reduce((sum, m) => sum + m, 0));
  let start = 0;
  for (const m of lengths) {
    for (let i = 0; i < m; i++) next[start + i] = start + (i + 1 === m ? 0 : i + 1);
    start += m;
  }
  return next;
}

function samePoints(a: Float64Array, b: Float64Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

function checkOrientation(mesh: TriMesh, problems: string[], limit: (what: string) => boolean): void {
  const { vertices, triangles } = mesh;
  for (let t = 0; t < triangles.length / 3; t++) {
    const o = orient(vertices, triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
    if (o <= 0 && limit('inverted')) problems.push(`inverted or degenerate triangle ${t} (orient ${o})`);
  }
}

function checkAdjacency(mesh: TriMesh, next: Int32Array, problems: string[], limit: (what: string) => boolean): void {
  const { triangles, neighbors } = mesh;
  for (let e = 0; e < triangles.length; e++) {
    const t = (e / 3) | 0;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    const u = neighbors[e];
    const consecutive = next[a] === b || next[b] === a;
    if (u < 0) {
      if (!consecutive && limit('non-contour')) problems.push(`non-contour edge ${a}–${b} of triangle ${t} has no neighbour`);
      continue;
    }
    if (consecutive && limit('contour')) problems.push(`contour edge ${a}–${b} of triangle ${t} has neighbour ${u}`);
    let back = -1;
    for (let k = 0; k < 3; k++) {
      const f = 3 * u + k;
      if (triangles[f] === b && triangles[3 * u + ((k + 1) % 3)] === a) back = f;
    }
    if (back < 0 || neighbors[back] !== t) {
      if (limit('asymmetric')) problems.push(`asymmetric adjacency: triangle ${t} edge ${a}–${b} → ${u} does not point back`);
    }
  }
}

/** Each undirected edge at most twice, each directed edge at most once, every contour edge present. */
function checkEdgeUse(mesh: TriMesh, next: Int32Array, problems: string[], limit: (what: string) => boolean): void {
  const { triangles } = mesh;
  const n = mesh.vertices.length >> 1;
  const keys = new Float64Array(triangles.length);
  const directed = new Float64Array(triangles.length);
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    keys[e] = Math.min(a, b) * n + Math.max(a, b);
    directed[e] = a * n + b;
  }
  keys.sort();
  directed.sort();
  for (let i = 0; i + 2 < keys.length; i++) {
    if (keys[i] === keys[i + 2] && limit('edge')) problems.push(`edge ${Math.floor(keys[i] / n)}–${keys[i] % n} used by more than two triangles`);
  }
  for (let i = 0; i + 1 < directed.length; i++) {
    if (directed[i] === directed[i + 1] && limit('overlap')) problems.push(`overlapping triangles share directed edge ${Math.floor(directed[i] / n)}→${directed[i] % n}`);
  }
  for (let a = 0; a < n; a++) {
    const b = next[a];
    if (!sortedHas(keys, Math.min(a, b) * n + Math.max(a, b)) && limit('missing')) problems.push(`missing contour edge ${a}–${b}`);
  }
}

function sortedHas(sorted: Float64Array, key: number): boolean {
  let lo = 0;
  let hi = sorted.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid] < key) lo = mid + 1;
    else hi = mid;
  }
  return lo < sorted.length && sorted[lo] === key;
}

function checkArea(mesh: TriMesh, points: Float64Array, holes: readonly Contour[], problems: string[]): void {
  const { vertices, triangles } = mesh;
  let sum = 0;
  for (let e = 0; e < triangles.length; e += 3) {
    const a = 2 * triangles[e];
    const b = 2 * triangles[e + 1];
    const c = 2 * triangles[e + 2];
    sum += Math.abs((vertices[b] - vertices[a]) * (vertices[c + 1] - vertices[a + 1]) - (vertices[b + 1] - vertices[a + 1]) * (vertices[c] - vertices[a])) / 2;
  }
  let area = ringArea(points);
  for (const hole of holes) area -= ringArea(hole.points);
  if (!(Math.abs(sum - area) <= 1e-9 * Math.max(area, Number.MIN_VALUE))) {
    problems.push(`triangle areas sum to ${sum}, polygon area${holes.length ? ' minus holes' : ''} is ${area}`);
  }
}

function ringArea(points: Float64Array): number {
  let twice = 0;
  const m = points.length >> 1;
  for (let i = 0, j = m - 1; i < m; j = i++) twice += points[2 * j] * points[2 * i + 1] - points[2 * i] * points[2 * j + 1];
  return Math.abs(twice) / 2;
}

function checkDualGraph(mesh: TriMesh, holeCount: number, problems: string[]): void {
  const { neighbors } = mesh;
  const count = neighbors.length / 3;
  const n = mesh.vertices.length >> 1;
  const want = n - 2 + 2 * holeCount;
  if (count !== want) {
    problems.push(`${count} triangles for ${n} points and ${holeCount} holes: want ${want} (${holeCount ? 'dual graph has the wrong number of cycles' : 'dual graph not a tree'})`);
  }
  if (count === 0) return;
  const seen = new Uint8Array(count);
  const stack = new Int32Array(count);
  let top = 0;
  let reached = 1;
  seen[0] = 1;
  stack[top++] = 0;
  while (top > 0) {
    const t = stack[--top];
    for (let k = 0; k < 3; k++) {
      const u = neighbors[3 * t + k];
      if (u >= 0 && !seen[u]) {
        seen[u] = 1;
        reached++;
        stack[top++] = u;
      }
    }
  }
  if (reached !== count) problems.push(`dual graph not connected: ${reached} of ${count} triangles reached`);
}
