import type { TriMesh } from '../types.ts';
import { orient } from '../math/orient.ts';
import type { DeformationMesh } from './refineMesh.ts';

/**
 * Checks that a deformation mesh tiles its contour CDT's polygon exactly and links back to the CDT; returns
 * the problems found, an empty list when the mesh is fine.
 *
 * Checked: array lengths and ids; every triangle counter-clockwise on screen (`orient` > 0); adjacency
 * symmetric; every edge in at most two triangles; the `-1` edges form one closed ring through exactly the
 * `boundaryVertexCount` boundary vertices, passing the polygon's points 0..n-1 in order, with every added
 * boundary point on its contour edge; Euler characteristic 1 (a disk) with every vertex used; triangle
 * areas sum to the polygon's area (relative 1e-9); each vertex lies in (or within 1e-9 px of) its `cdtTriangle`.
 * @param mesh The refined mesh (image pixels).
 * @param cdt The contour CDT it was made from (its vertices are the polygon).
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
  checkRing(mesh, cdt.vertices.length >> 1, add);
  checkEuler(mesh, add);
  checkArea(mesh, cdt.vertices.subarray(0, cdt.vertices.length), add);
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

/** The -1 half-edges must chain into one loop over the boundary vertices, meeting polygon points in order. */
function checkRing(mesh: DeformationMesh, n: number, add: Add): void {
  const { triangles, neighbors, vertices, boundaryVertexCount } = mesh;
  const next = new Int32Array(boundaryVertexCount).fill(-1);
  for (let e = 0; e < triangles.length; e++) {
    if (neighbors[e] >= 0) continue;
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    if (a >= boundaryVertexCount || b >= boundaryVertexCount) return add('ring', `boundary edge ${a}–${b} uses an interior vertex`);
    if (next[a] >= 0) return add('ring', `boundary vertex ${a} starts two boundary edges`);
    next[a] = b;
  }
  let v = 0;
  let steps = 0;
  let lastPolygon = 0;
  let direction = 0;
  let lastSeen = 0;
  do {
    const w = next[v];
    if (w < 0) return add('ring', `boundary vertex ${v} starts no boundary edge`);
    if (w < n) {
      const step = (w - lastPolygon + n) % n;
      const d = step === 1 ? 1 : step === n - 1 ? -1 : 0;
      if (d === 0 || (direction !== 0 && d !== direction)) return add('ring', `polygon points ${lastPolygon} then ${w} out of order`);
      direction = d;
      lastPolygon = w;
    } else if (!onSegment(vertices, lastPolygon, direction >= 0 ? (lastPolygon + 1) % n : (lastPolygon + n - 1) % n, w, direction, n)) {
      add('ring', `added boundary point ${w} is not on its contour edge`);
    }
    lastSeen = w;
    v = w;
    steps++;
  } while (v !== 0 && steps <= boundaryVertexCount);
  if (steps !== boundaryVertexCount || lastSeen !== 0) add('ring', `boundary ring has ${steps} edges for ${boundaryVertexCount} boundary vertices`);
}

function onSegment(vertices: Float64Array, i: number, j: number, p: number, direction: number, n: number): boolean {
  // Until the walk's direction is known, accept either neighbouring edge of polygon point i.
  if (direction === 0) return onSegment(vertices, i, (i + 1) % n, p, 1, n) || onSegment(vertices, i, (i + n - 1) % n, p, 1, n);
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

function checkEuler(mesh: TriMesh, add: Add): void {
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
  if (chi !== 1) add('euler', `V − E + F = ${chi}, want 1 (a disk)`);
}

function checkArea(mesh: TriMesh, polygon: Float64Array, add: Add): void {
  const { vertices, triangles } = mesh;
  let sum = 0;
  for (let e = 0; e < triangles.length; e += 3) sum += Math.abs(orient(vertices, triangles[e], triangles[e + 1], triangles[e + 2])) / 2;
  let twice = 0;
  const m = polygon.length >> 1;
  for (let i = 0, j = m - 1; i < m; j = i++) twice += polygon[2 * j] * polygon[2 * i + 1] - polygon[2 * i] * polygon[2 * j + 1];
  const area = Math.abs(twice) / 2;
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
