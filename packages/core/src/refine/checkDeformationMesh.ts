import type { TriMesh } from '../types.ts';
import { orient } from '../math/orient.ts';
import type { DeformationMesh } from './refineMesh.ts';
import { contourRings } from './contourRings.ts';

/**
 * Checks that a deformation mesh tiles its contour CDT's polygon exactly and links back to the CDT; returns
 * the problems found, an empty list when the mesh is fine.
 *
 * Checked: array lengths and ids; every triangle counter-clockwise on screen (`orient` > 0); adjacency
 * symmetric; every edge in at most two triangles; the `-1` edges form one closed loop per contour ring of
 * the CDT (outline, holes: `contourRings`) through exactly the `boundaryVertexCount` boundary vertices,
 * passing each ring's points in order, with every added boundary point on its contour edge; Euler
 * characteristic 1 − holes with every vertex used; triangle areas sum to the polygon's area less the holes'
 * (relative 1e-9, so no triangle lies in a hole); each vertex lies in (or within 1e-9 px of) its `cdtTriangle`.
 * @param mesh The refined mesh (image pixels).
 * @param cdt The contour CDT it was made from (its vertices are the polygon's points, then each hole's).
 * @returns Human-readable problems, at most a few per kind.
 * @example expect(checkDeformationMesh(refineMesh(rig.mesh), rig.mesh)).toEqual([])
 */
export function checkDeformationMesh(mesh: DeformationMesh, cdt: TriMesh): string[] {
  const { vertices, triangles, neighbors, cdtTriangle } = mesh;
  const count = vertices.length >> 1;
  if (triangles.length % 3 !== 0 || neighbors.length !== triangles.length || cdtTriangle.length !== count) {
    return [`array lengths: ${triangles.length} ids, ${neighbors.length} neighbours, ${cdtTriangle.length} cdtTriangle for ${count} vertices`];
  }
  for (let e = 0; e < triangles.length; e++) {
    if (triangles[e] >= count) return [`triangle ${(e / 3) | 0} uses vertex ${triangles[e]} of ${count}`];
    if (neighbors[e] < -1 || neighbors[e] >= triangles.length / 3) return [`triangle ${(e / 3) | 0} has neighbour ${neighbors[e]}`];
  }
  const problems: string[] = [];
  const add = (kind: string, message: string) => {
    if (problems.filter((p) => p.startsWith(kind)).length < 5) problems.push(`${kind}: ${message}`);
  };
  for (let t = 0; t < triangles.length / 3; t++) {
    const o = orient(vertices, triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
    if (!(o > 0)) add('inverted', `triangle ${t} (orient ${o})`);
  }
  checkAdjacency(mesh, add);
  const starts = contourRings(cdt);
  checkRings(mesh, starts, add);
  checkEuler(mesh, starts.length - 1, add);
  checkArea(mesh, cdt.vertices, starts, add);
  checkLinks(mesh, cdt, add);
  return problems;
}

type Add = (kind: string, message: string) => void;

function checkAdjacency(mesh: TriMesh, add: Add): void {
  const { triangles, neighbors } = mesh;
  for (let e = 0; e < triangles.length; e++) {
    const u = neighbors[e];
    if (u < 0) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    let back = -1;
    for (let k = 0; k < 3; k++) if (triangles[3 * u + k] === b && triangles[3 * u + ((k + 1) % 3)] === a) back = 3 * u + k;
    if (back < 0 || neighbors[back] !== ((e / 3) | 0)) add('asymmetric', `edge ${a}–${b} of triangle ${(e / 3) | 0}`);
  }
}

/**
 * The -1 half-edges must chain into one loop per contour ring (outline, holes) over exactly the boundary
 * vertices, each meeting its ring's points in order.
 */
function checkRings(mesh: DeformationMesh, starts: Uint32Array, add: Add): void {
  const { triangles, neighbors, boundaryVertexCount } = mesh;
  const next = new Int32Array(boundaryVertexCount).fill(-1);
  for (let e = 0; e < triangles.length; e++) {
    if (neighbors[e] >= 0) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    if (a >= boundaryVertexCount || b >= boundaryVertexCount) return add('ring', `boundary edge ${a}–${b} uses an interior vertex`);
    if (next[a] >= 0) return add('ring', `boundary vertex ${a} starts two boundary edges`);
    next[a] = b;
  }
  let steps = 0;
  for (let r = 0; r + 1 < starts.length; r++) {
    const walked = checkRing(mesh, next, starts[r], starts[r + 1] - starts[r], starts[starts.length - 1], add);
    if (walked < 0) return;
    steps += walked;
  }
  if (steps !== boundaryVertexCount) add('ring', `boundary rings have ${steps} edges for ${boundaryVertexCount} boundary vertices`);
}

/**
 * Walks the boundary loop from ring point `first` (ring of n points first..first+n-1 of the CDT's `points`);
 * returns its edge count, -1 when broken.
 */
function checkRing(mesh: DeformationMesh, next: Int32Array, first: number, n: number, points: number, add: Add): number {
  const { vertices, boundaryVertexCount } = mesh;
  const ring = (i: number) => first + (((i % n) + n) % n);
  let v = first;
  let steps = 0;
  let lastPolygon = 0;
  let direction = 0;
  let lastSeen = first;
  do {
    const w = next[v];
    if (w < 0) {
      add('ring', `boundary vertex ${v} starts no boundary edge`);
      return -1;
    }
    if (w >= first && w < first + n) {
      const step = (w - first - lastPolygon + n) % n;
      const d = step === 1 ? 1 : step === n - 1 ? -1 : 0;
      if (d === 0 || (direction !== 0 && d !== direction)) {
        add('ring', `ring points ${ring(lastPolygon)} then ${w} out of order`);
        return -1;
      }
      direction = d;
      lastPolygon = w - first;
    } else if (w < points) {
      add('ring', `boundary walk from ${first} reached point ${w} of another ring`);
      return -1;
    } else {
      const here = ring(lastPolygon);
      const ok = direction === 0
        ? onSegment(vertices, here, ring(lastPolygon + 1), w) || onSegment(vertices, here, ring(lastPolygon - 1), w)
        : onSegment(vertices, here, ring(lastPolygon + direction), w);
      if (!ok) add('ring', `added boundary point ${w} is not on its contour edge`);
    }
    lastSeen = w;
    v = w;
    steps++;
  } while (v !== first && steps <= boundaryVertexCount);
  if (lastSeen !== first) add('ring', `boundary walk from ${first} does not close`);
  return steps;
}

function onSegment(vertices: Float64Array, i: number, j: number, p: number): boolean {
  const ax = vertices[2 * i];
  const ay = vertices[2 * i + 1];
  const ex = vertices[2 * j] - ax;
  const ey = vertices[2 * j + 1] - ay;
  const px = vertices[2 * p] - ax;
  const py = vertices[2 * p + 1] - ay;
  const length = Math.hypot(ex, ey);
  const s = (px * ex + py * ey) / (length * length);
  return s > 0 && s < 1 && Math.abs(ex * py - ey * px) / length < 1e-9 * Math.max(1, length);
}

function checkEuler(mesh: TriMesh, rings: number, add: Add): void {
  const { triangles, neighbors } = mesh;
  const count = mesh.vertices.length >> 1;
  const used = new Uint8Array(count);
  for (let e = 0; e < triangles.length; e++) used[triangles[e]] = 1;
  const unused = count - used.reduce((s, u) => s + u, 0);
  if (unused > 0) add('unused', `${unused} vertices in no triangle`);
  let boundary = 0;
  for (let e = 0; e < neighbors.length; e++) if (neighbors[e] < 0) boundary++;
  const edges = (triangles.length - boundary) / 2 + boundary;
  const chi = count - edges + triangles.length / 3;
  // A disk with h holes: V − E + F = 1 − h.
  if (chi !== 2 - rings) add('euler', `V − E + F = ${chi}, want ${2 - rings} (a disk with ${rings - 1} holes)`);
}

function checkArea(mesh: TriMesh, polygon: Float64Array, starts: Uint32Array, add: Add): void {
  const { vertices, triangles } = mesh;
  let sum = 0;
  for (let e = 0; e < triangles.length; e += 3) sum += Math.abs(orient(vertices, triangles[e], triangles[e + 1], triangles[e + 2])) / 2;
  let area = 0;
  for (let r = 0; r + 1 < starts.length; r++) {
    let twice = 0;
    for (let i = starts[r], j = starts[r + 1] - 1; i < starts[r + 1]; j = i++) twice += polygon[2 * j] * polygon[2 * i + 1] - polygon[2 * i] * polygon[2 * j + 1];
    area += ((r === 0 ? 1 : -1) * Math.abs(twice)) / 2;
  }
  if (!(Math.abs(sum - area) <= 1e-9 * area)) add('area', `triangles sum to ${sum}, polygon area is ${area}`);
}

function checkLinks(mesh: DeformationMesh, cdt: TriMesh, add: Add): void {
  const { vertices, cdtTriangle } = mesh;
  for (let v = 0; v < cdtTriangle.length; v++) {
    const t = cdtTriangle[v];
    if (t < 0 || t >= cdt.triangles.length / 3) {
      add('link', `vertex ${v} has CDT triangle ${t}`);
      continue;
    }
    const d = distanceToTriangle(cdt, t, vertices[2 * v], vertices[2 * v + 1]);
    if (d > 1e-9) add('link', `vertex ${v} is ${d} px outside its CDT triangle ${t}`);
  }
}

function distanceToTriangle(cdt: TriMesh, t: number, x: number, y: number): number {
  const { vertices, triangles } = cdt;
  let inside = true;
  let nearest = Infinity;
  for (let k = 0; k < 3; k++) {
    const a = 2 * triangles[3 * t + k];
    const b = 2 * triangles[3 * t + ((k + 1) % 3)];
    const ex = vertices[b] - vertices[a];
    const ey = vertices[b + 1] - vertices[a + 1];
    const px = x - vertices[a];
    const py = y - vertices[a + 1];
    // orient > 0 (counter-clockwise on screen) means the cross product is negative for inside points.
    if (ex * py - ey * px > 0) inside = false;
    const s = Math.min(1, Math.max(0, (px * ex + py * ey) / (ex * ex + ey * ey || 1)));
    nearest = Math.min(nearest, Math.hypot(px - s * ex, py - s * ey));
  }
  return inside ? 0 : nearest;
}
