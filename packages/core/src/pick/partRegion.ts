import type { TriMesh } from '../types.ts';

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
 * - On a mesh whose adjacency has cycles (not produced by the contour CDT), the flood may reach around the
 *   pivot's triangle: the region is then everything connected to the tip without crossing the pivot's triangle.
 *
 * @param mesh The contour-only CDT (`neighbors` -1 on contour edges).
 * @param pivotTriangle The triangle holding the pivot joint, or -1.
 * @param tipTriangle The triangle holding the tip joint, or -1 (then treated as the pivot's triangle).
 * @param pivotX Pivot x in image pixels.
 * @param pivotY Pivot y in image pixels.
 * @param tipX Tip x in image pixels.
 * @param tipY Tip y in image pixels.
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
): Uint32Array {
  const triangleCount = mesh.triangles.length / 3;
  if (pivotTriangle < 0 || pivotTriangle >= triangleCount) return new Uint32Array(0);
  let seed = tipTriangle;
  if (seed < 0 || seed >= triangleCount || seed === pivotTriangle) {
    const edge = exitEdge(mesh, pivotTriangle, pivotX, pivotY, tipX - pivotX, tipY - pivotY);
    seed = edge < 0 ? -1 : mesh.neighbors[3 * pivotTriangle + edge];
  }
  if (seed < 0) return new Uint32Array(0);
  return floodExcluding(mesh.neighbors, triangleCount, seed, pivotTriangle);
}

/** All triangles connected to `seed` through `neighbors` without entering `excluded`, sorted ascending. */
function floodExcluding(neighbors: Int32Array, triangleCount: number, seed: number, excluded: number): Uint32Array {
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
      if (n < 0 || seen[n]) continue;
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
