import type { ChordalAxis, TriMesh } from '../types.ts';
import type { Branch } from './traceBranches.ts';
import type { OutlineLinks } from './linkOutline.ts';

/** Largest angle between each twig (branch point → its end) and the limb's own direction: 70°. */
const MAX_TWIG_ANGLE = (70 * Math.PI) / 180;
/** Deepest notch between the twigs, as a fraction of the distance between their ends (0: a straight end). */
const MAX_NOTCH = 0.1;
/** Longest twig (farthest axis point from the branch point), as a fraction of the distance between their ends. */
const MAX_TWIG = 0.7;
/** Farthest the outline between the twigs' corners strays from the line through them, as a fraction of its length. */
const MAX_STRAY = 0.1;
/** Sharpest turn of the outline between the corners: 30°. */
const MAX_TURN = (30 * Math.PI) / 180;
/** How near a twig's corner vertex a sharp turn may be and still be that corner, as a fraction of the chord. */
const CORNER_REACH = 0.2;

/**
 * Joins the two corners of one flat end into one end: where a branch point B of degree 3 has two terminal
 * twigs that both carry on the direction of its third branch (the limb, the "trunk") and the outline between
 * their ends makes no notch, both twigs are removed and the limb ends at B.
 *
 * Why: a limb that widens to a straight end (a fish's fan tail, a flared sleeve) gives Teddy's axis
 * a fork into the end's two corners, and each corner, as far from B as the end is wide, is significant to the
 * reach, protrusion and area tests of `pruneBranches`: two ends for one part. Two real parts forking (two legs,
 * two fingers, a forked tail's lobes) have the outline dip between them, up to their crotch; a flat end's
 * outline runs straight across. The tests, all needed (thresholds below, set on 24 generated fish and checked
 * against the random creatures of `creatures.test.ts`, every shared character's skeleton unchanged):
 * - notch: V, the vertex of B's junction triangle shared by the twigs' two edges, is the outline point between
 *   them nearest B (the crotch of two legs); it lies at most `MAX_NOTCH` of the chord between the twigs' ends
 *   towards B;
 * - short twigs: no twig point lies farther from B than `MAX_TWIG` of that chord (legs and fingers are long);
 * - direction: both twigs point within `MAX_TWIG_ANGLE` of the trunk's direction into B (a T's arms are square);
 * - straight: from V to each twig's corner (the contour vertex nearest its end) the outline turns nowhere by more
 *   than `MAX_TURN` (a Y-shaped body's limbs meet it at armpits) and strays from the line between the corners
 *   by at most `MAX_STRAY` of its length (a round body's arc between two limbs bulges).
 * Of several pairs at one branch point (all three branches ending), the flattest goes.
 *
 * Hand-written: no library does this; it is this project's addition to Teddy's pruning, like `pruneBranches`.
 * @param axis The chordal axis (image pixels; `vertexTriangles` into `mesh`).
 * @param mesh The contour CDT the axis was built on.
 * @param links Its outline links (`linkOutline`).
 * @param branches The branches (mutated: the twigs of each flat end get `alive = false`).
 * @param incident Per node (axis vertex id), the ids of the branches that start or end there.
 * @param degree Per axis vertex, its node degree (mutated: B drops to 1, each twig's end to 0).
 * @returns How many flat ends were joined.
 * @example mergeFlatEnds(axis, mesh, linkOutline(mesh), traced.branches, incident, degree) // 1: a fan tail's two corners, now one end
 */
export function mergeFlatEnds(
  axis: ChordalAxis,
  mesh: TriMesh,
  links: OutlineLinks,
  branches: Branch[],
  incident: ReadonlyMap<number, readonly number[]>,
  degree: Int32Array,
): number {
  const p = axis.vertices;
  let joined = 0;
  for (const [node, ids] of incident) {
    if (degree[node] !== 3) continue;
    const live = ids.filter((id) => branches[id].alive);
    if (live.length !== 3 || new Set(live).size !== 3) continue;
    const paths = live.map((id) => fromNode(branches[id].path, node));
    const terminal = paths.map((path) => degree[path[path.length - 1]] === 1);
    let best: { a: number; b: number; score: number } | null = null;
    for (let trunk = 0; trunk < 3; trunk++) {
      const [a, b] = [(trunk + 1) % 3, (trunk + 2) % 3];
      if (!terminal[a] || !terminal[b]) continue;
      const score = flatness(mesh, node, paths[trunk], paths[a], paths[b]);
      if (score !== null && (best === null || score < best.score)) best = { a, b, score };
    }
    if (best === null) continue;
    for (const twig of [best.a, best.b]) {
      const path = paths[twig];
      branches[live[twig]].alive = false;
      degree[path[path.length - 1]]--;
      degree[node]--;
    }
    joined++;
  }
  return joined;
  function fromNode(path: readonly number[], start: number): readonly number[] {
    return path[0] === start ? path : path.slice().reverse();
  }
  /** Null when the twigs are two parts; else a score, lower = flatter (the notch depth plus the larger angle). */
  function flatness(meshData: TriMesh, node: number, trunk: readonly number[], a: readonly number[], b: readonly number[]): number | null {
    const [bx, by] = [p[2 * node], p[2 * node + 1]];
    const triangle = axis.vertexTriangles[node];
    if (triangle < 0) return null;
    const corner = sharedVertex(meshData, triangle, p, a[1], b[1]);
    if (corner < 0) return null;
    const ends = [a[a.length - 1], b[b.length - 1]];
    const [ax, ay, ex, ey] = [p[2 * ends[0]], p[2 * ends[0] + 1], p[2 * ends[1]], p[2 * ends[1] + 1]];
    const chord = Math.hypot(ex - ax, ey - ay);
    if (!(chord > 0)) return null;
    let twig = 0;
    for (const path of [a, b]) for (const v of path) twig = Math.max(twig, Math.hypot(p[2 * v] - bx, p[2 * v + 1] - by));
    if (twig > MAX_TWIG * chord) return null;
    // The trunk's direction into B: from its point about one junction radius back (or its far end) to B.
    const radius = Math.hypot(meshData.vertices[2 * corner] - bx, meshData.vertices[2 * corner + 1] - by);
    let back = trunk[trunk.length - 1];
    for (const v of trunk) {
      if (Math.hypot(p[2 * v] - bx, p[2 * v + 1] - by) >= radius) {
        back = v;
        break;
      }
    }
    const forward = Math.atan2(by - p[2 * back + 1], bx - p[2 * back]);
    let worstAngle = 0;
    for (const e of ends) worstAngle = Math.max(worstAngle, Math.abs(wrap(Math.atan2(p[2 * e + 1] - by, p[2 * e] - bx) - forward)));
    if (worstAngle > MAX_TWIG_ANGLE) return null;
    // The notch: the corner's signed distance from the chord, positive on B's side.
    const side = (x: number, y: number) => ((ex - ax) * (y - ay) - (ey - ay) * (x - ax)) / chord;
    const nodeSide = Math.sign(side(bx, by)) || 1;
    const depth = (nodeSide * side(meshData.vertices[2 * corner], meshData.vertices[2 * corner + 1])) / chord;
    if (depth > MAX_NOTCH) return null;
    if (!(outlineDeviation(meshData, links, corner, ends.map((e) => [p[2 * e], p[2 * e + 1]] as [number, number])) <= MAX_STRAY)) return null;
    return depth + worstAngle;
  }
}

/** The vertex of `triangle` shared by its two edges whose midpoints lie nearest axis points u and w (-1 if they are one edge). */
function sharedVertex(mesh: TriMesh, triangle: number, p: Float64Array, u: number, w: number): number {
  const edgeNearest = (v: number) => {
    let best = -1;
    let bestDistance = Infinity;
    for (let k = 0; k < 3; k++) {
      const i = mesh.triangles[3 * triangle + k];
      const j = mesh.triangles[3 * triangle + ((k + 1) % 3)];
      const mx = (mesh.vertices[2 * i] + mesh.vertices[2 * j]) / 2;
      const my = (mesh.vertices[2 * i + 1] + mesh.vertices[2 * j + 1]) / 2;
      const d = Math.hypot(mx - p[2 * v], my - p[2 * v + 1]);
      if (d < bestDistance) {
        bestDistance = d;
        best = k;
      }
    }
    return best;
  };
  const ku = edgeNearest(u);
  const kw = edgeNearest(w);
  if (ku < 0 || kw < 0 || ku === kw) return -1;
  // Edges k and k+1 share vertex k+1.
  const shared = (ku + 1) % 3 === kw ? kw : (kw + 1) % 3 === ku ? ku : -1;
  return shared < 0 ? -1 : mesh.triangles[3 * triangle + shared];
}

/** An angle wrapped to (−π, π]. */
function wrap(a: number): number {
  let x = a % (2 * Math.PI);
  if (x > Math.PI) x -= 2 * Math.PI;
  else if (x <= -Math.PI) x += 2 * Math.PI;
  return x;
}

/**
 * How far the outline between the twigs' ends strays from a straight line, over that line's length: from the
 * contour vertex nearest each end (the end's corner), the contour is walked from `corner` (the contour vertex
 * between the twigs) both ways to those corners, and the line runs between the two corners. Infinity when the
 * walk does not reach them within twice the line's length each way (a notch, or the other side of the shape).
 */
function outlineDeviation(mesh: TriMesh, links: OutlineLinks, corner: number, ends: [number, number][]): number {
  const v = mesh.vertices;
  const count = v.length >> 1;
  const { next, previous } = links;
  const nearest = ends.map(([x, y]) => {
    let best = -1;
    let bestDistance = Infinity;
    for (let i = 0; i < count; i++) {
      if (next[i] < 0) continue;
      const d = Math.hypot(v[2 * i] - x, v[2 * i + 1] - y);
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    }
    return best;
  });
  const [c1, c2] = nearest;
  if (c1 < 0 || c2 < 0 || c1 === c2) return Infinity;
  const [ax, ay, ex, ey] = [v[2 * c1], v[2 * c1 + 1], v[2 * c2], v[2 * c2 + 1]];
  const chord = Math.hypot(ex - ax, ey - ay);
  if (!(chord > 0)) return Infinity;
  let worst = 0;
  const reached = new Set<number>();
  for (const step of [next, previous]) {
    let i = corner;
    let arc = 0;
    for (;;) {
      worst = Math.max(worst, Math.abs((ex - ax) * (v[2 * i + 1] - ay) - (ey - ay) * (v[2 * i] - ax)) / chord);
      if (i !== c1 && i !== c2) {
        // A turn of the outline between the corners (an armpit, where a limb meets the body) is no flat end.
        const [h, k] = [previous[i], next[i]];
        if (h < 0 || k < 0) return Infinity;
        const turn = Math.atan2(
          (v[2 * i] - v[2 * h]) * (v[2 * k + 1] - v[2 * i + 1]) - (v[2 * i + 1] - v[2 * h + 1]) * (v[2 * k] - v[2 * i]),
          (v[2 * i] - v[2 * h]) * (v[2 * k] - v[2 * i]) + (v[2 * i + 1] - v[2 * h + 1]) * (v[2 * k + 1] - v[2 * i + 1]),
        );
        if (Math.abs(turn) > MAX_TURN) {
          // The end's own corner, met a vertex or two before the one nearest the twig's end: reached.
          const near = [c1, c2].find((c) => Math.hypot(v[2 * i] - v[2 * c], v[2 * i + 1] - v[2 * c + 1]) <= CORNER_REACH * chord);
          if (near === undefined) return Infinity;
          reached.add(near);
          break;
        }
      }
      if (i === c1 || i === c2) {
        reached.add(i);
        break;
      }
      const j = step[i];
      if (j < 0) return Infinity;
      arc += Math.hypot(v[2 * j] - v[2 * i], v[2 * j + 1] - v[2 * i + 1]);
      if (arc > 2 * chord) return Infinity;
      i = j;
    }
  }
  return reached.size === 2 ? worst / chord : Infinity;
}
