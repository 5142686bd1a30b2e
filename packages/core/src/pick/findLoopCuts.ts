import type { TriMesh } from '../types.ts';

/**
 * Where to cut each loop of a mesh with holes so that the paper's region flood is well defined: the chords
 * (interior edges) that, once treated as contour, leave the triangle adjacency a tree.
 *
 * The contour CDT of a polygon with h holes has h independent cycles in its triangle adjacency; the flood
 * of `partRegion` would go round a hole and come back into the body. The rule: on each loop, cut where the
 * shape is thinnest. Precisely, the kept chords are a maximum spanning tree of the adjacency weighted by
 * chord length (Kruskal, longest first), and the cuts are the chords left out; each cut is then the
 * shortest chord of the cycle it closes with the tree (the cycle property), i.e. the narrowest place of that
 * loop, typically a wrist or the contact of a hand with a hip rather than the body. Ties go to the chord
 * met first (lower triangle id, lower edge slot): deterministic for a given mesh.
 *
 * Where the user says instead: each point of `near` picks the chord nearest it (point–segment distance)
 * among those on a loop (the 2-core of the adjacency: what is left after peeling dangling limbs), and that
 * chord is cut in preference to any other; a preferred chord is kept only when the tree needs it (two
 * points on one loop: the second one's chord stays). Loops with no point get the thinnest cut.
 *
 * Chords to keep (`keep`, e.g. those along a picked bone, so that the picked part stays whole) are cut only
 * when nothing else on their loop can be: they enter the tree before any other chord.
 *
 * Without cycles (no holes) the answer is empty and costs one union-find pass.
 * @param mesh A triangle mesh (`neighbors` -1 on contour edges), image pixels.
 * @param near Optional points `[x0, y0, ...]` in image pixels, one per loop to cut there.
 * @param keep Optional, per half-edge (`3t + k`), 1 for a chord not to cut when avoidable (either half marks it).
 * @returns `[a0, b0, a1, b1, ...]`: per cut, the mesh vertex ids of the chord's two ends; as many cuts as
 *   the adjacency has independent cycles.
 * @example findLoopCuts(classifyTriangles(triangulatePolygon(outer, [hole]))) // Uint32Array [17, 52]: one cut
 */
export function findLoopCuts(mesh: TriMesh, near?: Float64Array, keep?: Uint8Array): Uint32Array {
  const { neighbors } = mesh;
  const count = neighbors.length / 3;
  const parent = new Int32Array(count);
  for (let t = 0; t < count; t++) parent[t] = t;
  let cycles = 0;
  for (let h = 0; h < 3 * count; h++) {
    const u = neighbors[h];
    if (u > ((h / 3) | 0) && !union(parent, (h / 3) | 0, u)) cycles++;
  }
  if (cycles === 0) return new Uint32Array(0);
  const chords = interiorChords(mesh);
  const preferred = near && near.length >= 2 ? preferredChords(mesh, chords, near) : new Uint8Array(chords.length);
  const order = Array.from(chords.keys());
  const kept = (h: number) => keep !== undefined && (keep[h] === 1 || keep[twinOf(mesh, h)] === 1);
  const weight = chords.map((h, i) => (preferred[i] ? -1 : kept(h) ? Infinity : chordLength(mesh, h)));
  order.sort((i, j) => (weight[j] === weight[i] ? i - j : weight[j] > weight[i] ? 1 : -1));
  for (let t = 0; t < count; t++) parent[t] = t;
  const cuts: number[] = [];
  for (const i of order) {
    const h = chords[i];
    if (union(parent, (h / 3) | 0, neighbors[h])) continue;
    cuts.push(mesh.triangles[h], mesh.triangles[h % 3 === 2 ? h - 2 : h + 1]);
  }
  return Uint32Array.from(cuts);
}

/** Joins the sets of a and b; false when they were already one (the edge closes a cycle). */
function union(parent: Int32Array, a: number, b: number): boolean {
  let ra = a;
  while (parent[ra] !== ra) ra = parent[ra] = parent[parent[ra]];
  let rb = b;
  while (parent[rb] !== rb) rb = parent[rb] = parent[parent[rb]];
  if (ra === rb) return false;
  parent[ra] = rb;
  return true;
}

/** The half-edge of the neighbouring triangle across half-edge h's edge. */
function twinOf(mesh: TriMesh, h: number): number {
  const t = (h / 3) | 0;
  const u = mesh.neighbors[h];
  for (let f = 3 * u; f < 3 * u + 3; f++) if (mesh.neighbors[f] === t) return f;
  return h;
}

/** One half-edge per interior edge (the one in the lower-id triangle), in half-edge order. */
function interiorChords(mesh: TriMesh): number[] {
  const chords: number[] = [];
  for (let h = 0; h < mesh.neighbors.length; h++) if (mesh.neighbors[h] > ((h / 3) | 0)) chords.push(h);
  return chords;
}

function chordLength(mesh: TriMesh, h: number): number {
  const { vertices: p, triangles } = mesh;
  const a = 2 * triangles[h];
  const b = 2 * triangles[h % 3 === 2 ? h - 2 : h + 1];
  return Math.hypot(p[b] - p[a], p[b + 1] - p[a + 1]);
}

/** Per chord, 1 when it is the loop chord nearest one of the points. */
function preferredChords(mesh: TriMesh, chords: readonly number[], near: Float64Array): Uint8Array {
  const onLoop = twoCore(mesh);
  const { vertices: p, triangles } = mesh;
  const preferred = new Uint8Array(chords.length);
  for (let q = 0; q + 1 < near.length; q += 2) {
    let best = -1;
    let bestDistance = Infinity;
    chords.forEach((h, i) => {
      if (!onLoop[(h / 3) | 0] || !onLoop[mesh.neighbors[h]]) return;
      const a = 2 * triangles[h];
      const b = 2 * triangles[h % 3 === 2 ? h - 2 : h + 1];
      const d = segmentDistance(p[a], p[a + 1], p[b], p[b + 1], near[q], near[q + 1]);
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    });
    if (best >= 0) preferred[best] = 1;
  }
  return preferred;
}

/** Per triangle, 1 when it survives peeling triangles with at most one neighbour: the triangles on loops and between them. */
function twoCore(mesh: TriMesh): Uint8Array {
  const { neighbors } = mesh;
  const count = neighbors.length / 3;
  const degree = new Int32Array(count);
  const alive = new Uint8Array(count).fill(1);
  const stack: number[] = [];
  for (let t = 0; t < count; t++) {
    for (let k = 0; k < 3; k++) if (neighbors[3 * t + k] >= 0) degree[t]++;
    if (degree[t] <= 1) stack.push(t);
  }
  while (stack.length > 0) {
    const t = stack.pop() as number;
    if (!alive[t]) continue;
    alive[t] = 0;
    for (let k = 0; k < 3; k++) {
      const u = neighbors[3 * t + k];
      if (u >= 0 && alive[u] && --degree[u] <= 1) stack.push(u);
    }
  }
  return alive;
}

function segmentDistance(ax: number, ay: number, bx: number, by: number, x: number, y: number): number {
  const ex = bx - ax;
  const ey = by - ay;
  const lengthSquared = ex * ex + ey * ey;
  const s = lengthSquared > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / lengthSquared)) : 0;
  return Math.hypot(x - ax - s * ex, y - ay - s * ey);
}
