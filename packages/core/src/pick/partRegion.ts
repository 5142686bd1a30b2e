import type { TriMesh } from '../types.ts';
import { findLoopCuts } from './findLoopCuts.ts';

/**
 * The triangles a picked part moves: the paper's flood from the pivot's triangle through its edge facing the tip.
 *
 * The contour-only CDT of a polygon without holes has a tree for its triangle adjacency, so leaving the
 * pivot's triangle through the edge facing the tip and flooding is the same as removing the pivot's
 * triangle and keeping the subtree that holds the tip's triangle; that is what is done (an iterative
 * flood over `neighbors` from the tip's triangle that never enters the pivot's triangle).
 *
 * Decisions where the paper is silent:
 * - The pivot's triangle is NOT in the region: it is the hinge. Rotating the region moves the hinge's
 *   vertices shared with the region and leaves its others in place, so the hinge stretches (the paper's FK).
 * - Pivot and tip in the same triangle (a bone shorter than one triangle): the edge facing the tip is the
 *   one the ray from the pivot through the tip leaves that triangle by; the region is the subtree beyond it,
 *   or empty when that edge lies on the contour (nothing of the shape lies beyond the tip).
 * - A pivot triangle of -1 (an empty mesh) gives an empty region; callers locate unknown joints first.
 * - Holes: the CDT of a polygon with holes has cycles in its adjacency, and a flood could go round a hole
 *   and back into the body. Each loop is cut at one chord, which the flood treats as contour, so the
 *   adjacency is a tree again and the rule above holds unchanged: `cuts` when given and not empty (the user's); by
 *   default where each loop is thinnest (`findLoopCuts`) except along the picked bone itself, i.e. the chords
 *   of the shortest triangle path from the tip's triangle to the pivot's, so that the part between pivot and
 *   tip stays whole (an arm on the hip, picked at the upper arm, turns about the shoulder with its forearm,
 *   cut from the hip). A cut chord as the pivot triangle's exit edge gives an empty region.
 *
 * @param mesh The contour-only CDT (`neighbors` -1 on contour edges).
 * @param pivotTriangle The triangle holding the pivot joint, or -1.
 * @param tipTriangle The triangle holding the tip joint, or -1 (then treated as the pivot's triangle).
 * @param pivotX Pivot x in image pixels.
 * @param pivotY Pivot y in image pixels.
 * @param tipX Tip x in image pixels.
 * @param tipY Tip y in image pixels.
 * @param cuts Loop cuts, `[a0, b0, ...]` mesh vertex ids of chords the flood does not cross (`findLoopCuts`);
 *   default: as above, nothing (and one linear pass) for a mesh without holes.
 * @returns The region's triangle ids, sorted ascending.
 * @example partRegion(mesh, 4, 9, 10, 10, 40, 12)
 */
export function partRegion(
  mesh: TriMesh,
  pivotTriangle: number,
  tipTriangle: number,
  pivotX: number,
  pivotY: number,
  tipX: number,
  tipY: number,
  cuts?: Uint32Array,
): Uint32Array {
  const triangleCount = mesh.triangles.length / 3;
  if (pivotTriangle < 0 || pivotTriangle >= triangleCount) return new Uint32Array(0);
  let seed = tipTriangle;
  let exit = -1;
  if (seed < 0 || seed >= triangleCount || seed === pivotTriangle) {
    const edge = exitEdge(mesh, pivotTriangle, pivotX, pivotY, tipX - pivotX, tipY - pivotY);
    exit = edge < 0 ? -1 : 3 * pivotTriangle + edge;
    seed = exit < 0 ? -1 : mesh.neighbors[exit];
  }
  if (seed < 0) return new Uint32Array(0);
  const blocked = blockedHalfEdges(mesh, cuts && cuts.length >= 2 ? cuts : automaticCuts(mesh, seed, pivotTriangle, exit));
  if (exit >= 0 && blocked && blocked[exit]) return new Uint32Array(0);
  return floodExcluding(mesh.neighbors, triangleCount, seed, pivotTriangle, blocked);
}

/** `findLoopCuts` keeping the chords of the shortest triangle path from `seed` to `pivot` (and the exit edge); empty without cycles. */
function automaticCuts(mesh: TriMesh, seed: number, pivot: number, exit: number): Uint32Array {
  const { neighbors } = mesh;
  const count = neighbors.length / 3;
  let interior = 0;
  for (let h = 0; h < neighbors.length; h++) if (neighbors[h] >= 0) interior++;
  // A connected mesh's adjacency has interior / 2 − (count − 1) independent cycles: none, nothing to cut.
  if (interior / 2 <= count - 1) return new Uint32Array(0);
  const keep = new Uint8Array(neighbors.length);
  if (exit >= 0) keep[exit] = 1;
  const via = new Int32Array(count).fill(-1);
  const queue = new Int32Array(count);
  via[seed] = 3 * seed;
  queue[0] = seed;
  for (let head = 0, tail = 1; head < tail && via[pivot] < 0; head++) {
    const t = queue[head];
    for (let k = 0; k < 3; k++) {
      const u = neighbors[3 * t + k];
      if (u < 0 || via[u] >= 0) continue;
      via[u] = 3 * t + k;
      queue[tail++] = u;
    }
  }
  for (let t = pivot; t !== seed && via[t] >= 0; t = (via[t] / 3) | 0) keep[via[t]] = 1;
  return findLoopCuts(mesh, undefined, keep);
}

/** Per half-edge, 1 on a cut chord (either side); null when there is no cut. */
function blockedHalfEdges(mesh: TriMesh, cuts: Uint32Array): Uint8Array | null {
  if (cuts.length < 2) return null;
  const { triangles } = mesh;
  const blocked = new Uint8Array(triangles.length);
  for (let h = 0; h < triangles.length; h++) {
    const a = triangles[h];
    const b = triangles[h % 3 === 2 ? h - 2 : h + 1];
    for (let c = 0; c + 1 < cuts.length; c += 2) {
      if ((cuts[c] === a && cuts[c + 1] === b) || (cuts[c] === b && cuts[c + 1] === a)) blocked[h] = 1;
    }
  }
  return blocked;
}

/** All triangles connected to `seed` through `neighbors` (not across `blocked` half-edges) without entering `excluded`, sorted ascending. */
function floodExcluding(neighbors: Int32Array, triangleCount: number, seed: number, excluded: number, blocked: Uint8Array | null): Uint32Array {
  const seen = new Uint8Array(triangleCount);
  const stack = new Int32Array(triangleCount);
  seen[excluded] = 1;
  seen[seed] = 1;
  let top = 0;
  stack[top++] = seed;
  let count = 1;
  while (top > 0) {
    const t = stack[--top];
    for (let k = 0; k < 3; k++) {
      const n = neighbors[3 * t + k];
      if (n < 0 || seen[n] || (blocked !== null && blocked[3 * t + k])) continue;
      seen[n] = 1;
      stack[top++] = n;
      count++;
    }
  }
  seen[excluded] = 0;
  // Reading the marks in id order gives the sorted list without a sort.
  const region = new Uint32Array(count);
  for (let t = 0, i = 0; t < triangleCount; t++) if (seen[t]) region[i++] = t;
  return region;
}

/**
 * The edge k (from `triangles[3t + k]` to the next) through which the ray (x, y) + s·(dx, dy), s > 0,
 * leaves triangle t: the hit with the largest s, so a ray starting on an edge leaves by the far one. -1 if none.
 */
function exitEdge(mesh: TriMesh, t: number, x: number, y: number, dx: number, dy: number): number {
  if (dx === 0 && dy === 0) return -1;
  const { vertices, triangles } = mesh;
  let best = -1;
  let bestS = 0;
  for (let k = 0; k < 3; k++) {
    const a = triangles[3 * t + k];
    const b = triangles[3 * t + ((k + 1) % 3)];
    const ax = vertices[2 * a];
    const ay = vertices[2 * a + 1];
    const ex = vertices[2 * b] - ax;
    const ey = vertices[2 * b + 1] - ay;
    const denominator = dx * ey - dy * ex;
    if (denominator === 0) continue;
    // Solve (x, y) + s·d = a + r·e for s (along the ray) and r (along the edge).
    const s = ((ax - x) * ey - (ay - y) * ex) / denominator;
    const r = ((ax - x) * dy - (ay - y) * dx) / denominator;
    if (r < 0 || r > 1 || s <= bestS) continue;
    bestS = s;
    best = k;
  }
  return best;
}
