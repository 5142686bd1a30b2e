import type { TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { vertexAdjacency } from '../math/vertexAdjacency.ts';

/**
 * Moves each bone's part border onto its limb root (a chord across the limb), where that brings it nearer the pivot.
 *
 * The paper's pick regions end at CDT triangle edges, which on a long limb are long slanted chords: the elbow's
 * region may meet the upper arm 70 px from the elbow on a 40 px wide arm. A radial blend must start beyond
 * the farthest border point (else the part tears from its neighbour), so such a border makes the whole limb lag.
 * Here, for each bone k (parents first), a chord cuts the mesh: of the chords through k's head and through 7
 * more points along the bone, each turned up to 60° from the bone's perpendicular and clipped to the contour,
 * the one whose farther end lies nearest the pivot (`limbRootChord`: at an elbow the cross-section through
 * the joint, at a shoulder hung from the chest where the arm leaves the body). The vertices of k's zone
 * (labels of k's parent and of k's subtree) reachable from k's part on the tip side without crossing the chord
 * become k's part, the rest of the zone its parent's. The new labels are kept only when the part's farthest border point gets nearer the pivot
 * (the pick region's border may already be nearer: then nothing changes).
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
    const [bx, by] = limbDirection(polygon, joints, hierarchy, k, length);
    const cut = limbRootChord(polygon, jx, jy, bx, by, length);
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
 * The cut: a chord through (cx, cy) (a point of the bone) with unit normal (dx, dy) pointing to the bone's tip
 * side, reaching `minus` px (along −tangent) and `plus` px (along the tangent (−dy, dx)) to the contour.
 */
interface Chord {
  cx: number;
  cy: number;
  dx: number;
  dy: number;
  minus: number;
  plus: number;
}

/** Signed distance of vertex v along the chord's normal from the chord. */
function along(c: Chord, p: Float64Array, v: number): number {
  return (p[2 * v] - c.cx) * c.dx + (p[2 * v + 1] - c.cy) * c.dy;
}

/** True when the mesh edge (a, b) crosses the chord segment. */
function crosses(c: Chord, p: Float64Array, a: number, b: number): boolean {
  const sa = along(c, p, a);
  const sb = along(c, p, b);
  if ((sa > 0) === (sb > 0)) return false;
  const ta = -(p[2 * a] - c.cx) * c.dy + (p[2 * a + 1] - c.cy) * c.dx;
  const tb = -(p[2 * b] - c.cx) * c.dy + (p[2 * b + 1] - c.cy) * c.dx;
  const t = sa === sb ? ta : ta + ((tb - ta) * sa) / (sa - sb);
  // A little beyond the contour: edges along the contour at the chord's ends are cut too.
  return t >= -c.minus - 1 && t <= c.plus + 1;
}

/** Turns of the chord tried either side of the bone's perpendicular: up to 60° in 5° steps. */
const CHORD_TURNS = 12;
const CHORD_STEP = Math.PI / 36;
/** Points along the bone the chord is tried through: its head and 7 more, evenly, short of its tail (16 gain 0.5 px of ρ0). */
const CHORD_OFFSETS = 8;

/**
 * The limb root: of the chords through points of the bone (from its head towards its tail) within 60° of the
 * bone's perpendicular, the one whose ends lie nearest the pivot (the farther end counts).
 *
 * Through the head itself this is the limb's cross-section at a bend joint (an elbow). For a shoulder hung
 * from a branch point deep in the chest, the chord through the pivot runs across the whole chest; the chord
 * where the arm leaves the body is shorter and its ends nearer the pivot, so the arm's blend can start there
 * (the blend is radial about the pivot and must start beyond the part's farthest border point).
 */
function limbRootChord(polygon: Float64Array, jx: number, jy: number, bx: number, by: number, length: number): Chord {
  let best: Chord = { cx: jx, cy: jy, dx: bx, dy: by, minus: Infinity, plus: Infinity };
  let bestRadius = Infinity;
  for (let o = 0; o < CHORD_OFFSETS; o++) {
    const cx = jx + (bx * length * o) / CHORD_OFFSETS;
    const cy = jy + (by * length * o) / CHORD_OFFSETS;
    if (o > 0 && !insidePolygon(polygon, cx, cy)) continue;
    for (let i = -CHORD_TURNS; i <= CHORD_TURNS; i++) {
      const cos = Math.cos(i * CHORD_STEP);
      const sin = Math.sin(i * CHORD_STEP);
      const dx = cos * bx - sin * by;
      const dy = sin * bx + cos * by;
      const plus = rayToContour(polygon, cx, cy, -dy, dx);
      const minus = rayToContour(polygon, cx, cy, dy, -dx);
      if (!(plus + minus < Infinity)) continue;
      const radius = Math.max(Math.hypot(cx - dy * plus - jx, cy + dx * plus - jy), Math.hypot(cx + dy * minus - jx, cy - dx * minus - jy));
      // Ties (within a pixel) keep the chord nearer the head.
      if (radius < bestRadius - 1) {
        bestRadius = radius;
        best = { cx, cy, dx, dy, minus, plus };
      }
    }
  }
  return best;
}

/**
 * The unit direction the chord's normal follows: bone k's own, or, for a bone shorter than the limb's half width
 * at its head (a stub before an end joint), whose direction says nothing of the limb's, its parent's head to its
 * head (the limb it continues).
 */
function limbDirection(polygon: Float64Array, joints: Float64Array, hierarchy: BoneHierarchy, k: number, length: number): [number, number] {
  const head = hierarchy.boneHead[k];
  const tail = hierarchy.boneTail[k];
  const [jx, jy] = [joints[2 * head], joints[2 * head + 1]];
  const parent = hierarchy.boneParent[k];
  if (parent >= 0 && length < distanceToPolygon(polygon, jx, jy)) {
    const ph = hierarchy.boneHead[parent];
    const [dx, dy] = [jx - joints[2 * ph], jy - joints[2 * ph + 1]];
    const d = Math.hypot(dx, dy);
    if (d > 0) return [dx / d, dy / d];
  }
  return [(joints[2 * tail] - jx) / length, (joints[2 * tail + 1] - jy) / length];
}

/** Distance from (x, y) to the nearest contour segment, pixels. */
function distanceToPolygon(polygon: Float64Array, x: number, y: number): number {
  const n = polygon.length >> 1;
  let best = Infinity;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const [ax, ay] = [polygon[2 * j], polygon[2 * j + 1]];
    const [ex, ey] = [polygon[2 * i] - ax, polygon[2 * i + 1] - ay];
    const e2 = ex * ex + ey * ey;
    const t = e2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * ex + (y - ay) * ey) / e2)) : 0;
    best = Math.min(best, Math.hypot(x - ax - t * ex, y - ay - t * ey));
  }
  return best;
}

/** Even-odd point-in-polygon test. */
function insidePolygon(polygon: Float64Array, x: number, y: number): boolean {
  const n = polygon.length >> 1;
  let inside = false;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const yi = polygon[2 * i + 1];
    const yj = polygon[2 * j + 1];
    if ((yi > y) !== (yj > y) && x < polygon[2 * j] + ((y - yj) * (polygon[2 * i] - polygon[2 * j])) / (yi - yj)) inside = !inside;
  }
  return inside;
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
