import type { TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';

/**
 * Moves each bone's part border onto the chord through its pivot, where that brings the border nearer the pivot.
 *
 * The paper's pick regions end at CDT triangle edges, which on a long limb are long slanted chords: the elbow's
 * region may meet the upper arm 70 px from the elbow on a 40 px wide arm. A radial blend must start beyond
 * the farthest border point (else the part tears from its neighbour), so such a border makes the whole limb lag.
 * Here, for each bone k (parents first), the chord through k's head perpendicular to the bone (clipped to
 * the contour) cuts the mesh: the vertices of k's zone (labels of k's parent and of k's subtree) reachable
 * from k's part on the tip side without crossing the chord become k's part, the rest of the zone its
 * parent's. The new labels are kept only when the part's farthest border point gets nearer the pivot
 * (a chord through a pivot deep in the torso can be longer than the pick region's border: then nothing changes).
 * @param mesh The deformation mesh (image pixels).
 * @param polygon The outer contour `[x0, y0, ...]`, image pixels (the contour CDT's vertices).
 * @param labels Per mesh vertex, its bone label or -1 (the root's own part): updated in place.
 * @param joints Rest joints `[x0, y0, ...]`, image pixels.
 * @param hierarchy The bone hierarchy.
 * @returns `labels`.
 * @example cutPartsAtJoints(mesh, rig.mesh.vertices, labels, rig.skeleton.joints, h)
 */
export function cutPartsAtJoints(mesh: TriMesh, polygon: Float64Array, labels: Int32Array, joints: Float64Array, hierarchy: BoneHierarchy): Int32Array {
  const vertexCount = labels.length;
  const inside = new Uint8Array(hierarchy.boneHead.length);
  const reached = new Uint8Array(vertexCount);
  const queue = new Int32Array(vertexCount);
  const adjacency = vertexAdjacency(mesh.triangles, vertexCount);
  for (let i = 0; i < hierarchy.order.length; i++) {
    const k = hierarchy.order[i];
    const head = hierarchy.boneHead[k];
    const tail = hierarchy.boneTail[k];
    const jx = joints[2 * head];
    const jy = joints[2 * head + 1];
    const length = Math.hypot(joints[2 * tail] - jx, joints[2 * tail + 1] - jy);
    if (!(length > 0)) continue;
    const cut = shortestChord(polygon, jx, jy, (joints[2 * tail] - jx) / length, (joints[2 * tail + 1] - jy) / length);
    subtreeOf(hierarchy, k, inside);
    const parent = hierarchy.boneParent[k];
    const inZone = (v: number) => labels[v] === parent || (labels[v] >= 0 && inside[labels[v]] === 1);
    reached.fill(0);
    let top = 0;
    for (let v = 0; v < vertexCount; v++) {
      if (labels[v] >= 0 && inside[labels[v]] && along(cut, mesh.vertices, v) > 0) {
        reached[v] = 1;
        queue[top++] = v;
      }
    }
    while (top > 0) {
      const v = queue[--top];
      for (let p = adjacency.starts[v]; p < adjacency.starts[v + 1]; p++) {
        const u = adjacency.others[p];
        if (reached[u] || !inZone(u) || crosses(cut, mesh.vertices, v, u)) continue;
        reached[u] = 1;
        queue[top++] = u;
      }
    }
    const before = borderRadius(mesh.triangles, mesh.vertices, (v) => labels[v] >= 0 && inside[labels[v]] === 1, jx, jy);
    const after = borderRadius(mesh.triangles, mesh.vertices, (v) => reached[v] === 1, jx, jy);
    if (!(after < before)) continue;
    for (let v = 0; v < vertexCount; v++) {
      if (!inZone(v)) continue;
      if (reached[v] && labels[v] === parent) labels[v] = k;
      else if (!reached[v]) labels[v] = parent;
    }
  }
  return labels;
}

/**
 * The cut: a chord through the pivot (jx, jy) with unit normal (dx, dy) pointing to the bone's tip side,
 * reaching `minus` px (along −tangent) and `plus` px (along the tangent (−dy, dx)) to the contour.
 */
interface Chord {
  jx: number;
  jy: number;
  dx: number;
  dy: number;
  minus: number;
  plus: number;
}

/** Signed distance of vertex v along the bone from the pivot. */
function along(c: Chord, p: Float64Array, v: number): number {
  return (p[2 * v] - c.jx) * c.dx + (p[2 * v + 1] - c.jy) * c.dy;
}

/** True when the mesh edge (a, b) crosses the chord segment. */
function crosses(c: Chord, p: Float64Array, a: number, b: number): boolean {
  const sa = along(c, p, a);
  const sb = along(c, p, b);
  if ((sa > 0) === (sb > 0)) return false;
  const ta = -(p[2 * a] - c.jx) * c.dy + (p[2 * a + 1] - c.jy) * c.dx;
  const tb = -(p[2 * b] - c.jx) * c.dy + (p[2 * b + 1] - c.jy) * c.dx;
  const t = sa === sb ? ta : ta + ((tb - ta) * sa) / (sa - sb);
  // A little beyond the contour: edges along the contour at the chord's ends are cut too.
  return t >= -c.minus - 1 && t <= c.plus + 1;
}

/** Turns of the chord tried either side of the bone's perpendicular: up to 60° in 5° steps. */
const CHORD_TURNS = 12;
const CHORD_STEP = Math.PI / 36;

/**
 * The shortest chord through the pivot within 60° of the bone's perpendicular: the limb's cross-section at
 * the joint (at a bend joint the bone's own perpendicular can run along the parent limb instead of across it).
 */
function shortestChord(polygon: Float64Array, jx: number, jy: number, bx: number, by: number): Chord {
  let best: Chord = { jx, jy, dx: bx, dy: by, minus: Infinity, plus: Infinity };
  for (let i = -CHORD_TURNS; i <= CHORD_TURNS; i++) {
    const cos = Math.cos(i * CHORD_STEP);
    const sin = Math.sin(i * CHORD_STEP);
    const dx = cos * bx - sin * by;
    const dy = sin * bx + cos * by;
    const plus = rayToContour(polygon, jx, jy, -dy, dx);
    const minus = rayToContour(polygon, jx, jy, dy, -dx);
    if (plus + minus < best.plus + best.minus) best = { jx, jy, dx, dy, minus, plus };
  }
  return best;
}

/** Distance from (x, y) along the unit direction (ux, uy) to the first contour crossing (Infinity when none). */
function rayToContour(polygon: Float64Array, x: number, y: number, ux: number, uy: number): number {
  const n = polygon.length >> 1;
  let best = Infinity;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const ax = polygon[2 * j] - x;
    const ay = polygon[2 * j + 1] - y;
    const ex = polygon[2 * i] - polygon[2 * j];
    const ey = polygon[2 * i + 1] - polygon[2 * j + 1];
    const denominator = ux * ey - uy * ex;
    if (denominator === 0) continue;
    const t = (ax * ey - ay * ex) / denominator;
    const s = (ax * uy - ay * ux) / denominator;
    if (t >= 0 && s >= 0 && s <= 1) best = Math.min(best, t);
  }
  return best;
}

/** Marks bone k and its descendants in `inside` (cleared first). */
function subtreeOf(hierarchy: BoneHierarchy, k: number, inside: Uint8Array): void {
  inside.fill(0);
  inside[k] = 1;
  for (let i = 0; i < hierarchy.order.length; i++) {
    const b = hierarchy.order[i];
    if (hierarchy.boneParent[b] >= 0 && inside[hierarchy.boneParent[b]]) inside[b] = 1;
  }
}

/** Farthest distance from (x, y) of a vertex in the set joined by a mesh edge to a vertex outside it (0 when none). */
function borderRadius(triangles: Uint32Array, p: Float64Array, inSet: (v: number) => boolean, x: number, y: number): number {
  let best = 0;
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    if (inSet(a) === inSet(b)) continue;
    best = Math.max(best, Math.hypot(p[2 * a] - x, p[2 * a + 1] - y), Math.hypot(p[2 * b] - x, p[2 * b + 1] - y));
  }
  return best;
}

/** Vertex-to-vertex adjacency (CSR) of a triangle mesh; interior edges appear twice, which the flood fill tolerates. */
function vertexAdjacency(triangles: Uint32Array, vertexCount: number): { starts: Int32Array; others: Int32Array } {
  const starts = new Int32Array(vertexCount + 1);
  for (let e = 0; e < triangles.length; e++) {
    starts[triangles[e] + 1]++;
    starts[triangles[e % 3 === 2 ? e - 2 : e + 1] + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) starts[v + 1] += starts[v];
  const next = starts.slice(0, vertexCount);
  const others = new Int32Array(2 * triangles.length);
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const b = triangles[e % 3 === 2 ? e - 2 : e + 1];
    others[next[a]++] = b;
    others[next[b]++] = a;
  }
  return { starts, others };
}
