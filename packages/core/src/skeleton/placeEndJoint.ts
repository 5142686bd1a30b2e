import type { ChordalAxis, TriMesh } from '../types.ts';
import { findLimbTip, type LimbTip } from './findLimbTip.ts';
import type { FloodScratch } from './floodTriangles.ts';
import { placeBranchJoint } from './placeBranchJoint.ts';
import { circumcircle, type Circle } from './circumcircle.ts';
import { triangleContains } from '../pick/triangleContains.ts';
import { smoothCapCentre } from './smoothCapCentre.ts';

/**
 * Weight of a disc's size over its reach in the cap score `c·d + (1 + capWeight)·r`: a bump on a round cap of
 * radius R is part of the cap when it is shorter than `capWeight`·(R − r), r its own radius (a tuft of hair on a
 * head, a knuckle on a fist), and a cap of its own when longer (an ear, a horn).
 */
const capWeight = 0.5;
/** How many times the winner is moved to the Voronoi vertex of its nearest outline points (while that scores better). */
const refineSteps = 3;
/**
 * The joint lies at least (1 − maxDepth) of the distance from the limb's branch point to its tip away from the
 * branch point. Measured from the branch point, not the tip: a round cap's tip is wherever Teddy's axis happened
 * to end on its rim (it moves with a turn or a rescale of the picture), the branch point's junction is stable.
 */
const maxDepth = 0.5;
/**
 * How far back from the axis end, in local widths, the limb's end (its cap region and its direction) reaches. A
 * round cap is about as long as it is wide and Teddy's axis may end anywhere on its rim (a spur into a corner of a
 * head): one width back the region can hold only the part of the cap near that spur, and whether it also holds the
 * cap's centre then changes with the sampling of the outline (a turn or a rescale of the picture); two widths
 * take in the whole cap whatever the spur.
 */
const capLength = 2;

/** Where an end joint goes: image pixels and a triangle of the mesh holding it. */
export interface EndJoint {
  readonly x: number;
  readonly y: number;
  readonly triangle: number;
}

/**
 * The centre of a limb's end cap: the stable place of an end joint, whatever the sampling of the outline.
 *
 * Where Teddy's absorption stops inside a round cap depends on how the outline is sampled (on a disc head it
 * can be anywhere on the rim), so the axis end is no stable joint. The cap's centre is: the centre of the
 * largest disc inside the shape at the limb's far end. With d the limb's direction at its end (`capDirection`)
 * and r(c) the distance from c to the outline (the radius of the largest disc centred at c), the joint is the
 * point c of the limb's end (the mesh beyond the path point where d starts) that maximises
 * c·d + (1 + `capWeight`)·r(c): how far its disc reaches along d, plus a bonus for its size. Moving towards the
 * tip from a cap's centre shrinks the disc faster than it gains reach, moving back loses reach at constant size,
 * moving sideways shrinks the disc: the cap's centre is a sharp maximum, whether the cap is round, flat or
 * tilted against d, which therefore need not be exact. The maximum is sought among the circumcentres of the
 * end's triangles (moved into their triangle when outside): the Voronoi vertices of the outline's samples,
 * which lie on the shape's medial axis and crowd at the centre of every round cap, so that the answer barely
 * depends on which samples there are; and among the axis points of the limb's end. The winner is then moved to
 * the circumcentre of its three nearest outline vertices (spread apart) while that scores better, which finds a
 * cap's centre even where no triangle has three corners on the cap. Last, the joint is the score-weighted mean
 * of the points near the winner, with exact distances to the outline's edges (`smoothCapCentre`): the winner
 * among a few candidates jumps as the outline's samples move (a rescale of the picture), the mean moves little.
 * For a disc head this gives the head's centre (even with a short spur or tuft on its rim), for a capsule arm the
 * hand's centre, for a flat bar end the point half a width inside it. The joint stays at least (1 − `maxDepth`) of the branch-point-to-tip distance from the
 * branch point, so a stubby limb's joint stays on its own side; measured from the branch point, whose junction
 * is stable, rather than from the tip, which on a round cap moves with a turn or rescale of the picture. Known
 * weakness: a sharp corner that d points into (a slanted flat end, d tilted by Teddy's axis veering into the
 * corner) scores nearly as well as the end's centre, and may win.
 *
 * @param axis The chordal axis (image pixels).
 * @param mesh The contour CDT (`vertices` `[x0, y0, ...]` image pixels, the outline's points).
 * @param path Axis vertex ids of the terminal branch from its branch point (or other end) to the end.
 * @param tip The limb's tip and end direction (`findLimbTip` on the same path).
 * @param scratch Flood arrays sized to the mesh's triangle count (overwritten).
 * @param segments The mesh's outline, `[x0, y0, x1, y1, ...]` per edge (`outlineSegments`), image pixels.
 * @param fromEnd True when `path[0]` is an end too (a skeleton without branch points): the shape's largest disc, when
 *   a limb sticks out of it towards this end, then also bounds the joint's depth (`bodyCentre`). Default false.
 * @returns The joint's position and a triangle holding it; the axis end and the tip's side triangle when no
 *   candidate qualifies.
 * @example placeEndJoint(axis, mesh, [0, 5, 6, 7], tip, scratch, outlineSegments(mesh)) // { x: 44.1, y: 36.2, triangle: 17 }
 */
export function placeEndJoint(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], tip: LimbTip, scratch: FloodScratch, segments: Float64Array, fromEnd = false): EndJoint {
  const end = path[path.length - 1];
  const base = path[0];
  const body = fromEnd ? bodyCentre(axis, mesh, path, tip) : null;
  const { dx, dy, back } = capDirection(axis, path, tip, body ? body.index : 0);
  const count = limbEnd(axis, mesh, path, back, scratch);
  const baseX = axis.vertices[2 * base];
  const baseY = axis.vertices[2 * base + 1];
  const closest = (1 - maxDepth) * Math.hypot(tip.x - baseX, tip.y - baseY);
  const best: Best = { x: axis.vertices[2 * end], y: axis.vertices[2 * end + 1], triangle: tip.sideTriangle, score: -Infinity };
  const consider = (x: number, y: number, triangle: number) => {
    if (Math.hypot(x - baseX, y - baseY) < closest) return;
    if (body && Math.hypot(x - body.x, y - body.y) < body.closest) return;
    const score = x * dx + y * dy + (1 + capWeight) * clearance(mesh.vertices, x, y);
    if (score > best.score) Object.assign(best, { x, y, triangle, score });
  };
  const candidates = gatherCandidates(axis, mesh, path, back, scratch.stack, count);
  // Best bound first: a candidate whose bound (its reach plus a distance to an outline vertex, which r(c) cannot
  // exceed) is no better than the best score so far cannot win, nor can any after it.
  const total = candidates.length / 4;
  const bounds = new Float64Array(total);
  for (let k = 0; k < total; k++) bounds[k] = candidates[4 * k] * dx + candidates[4 * k + 1] * dy + (1 + capWeight) * candidates[4 * k + 3];
  const order = Uint32Array.from({ length: total }, (_, k) => k).sort((p, q) => bounds[q] - bounds[p]);
  for (const k of order) {
    if (bounds[k] <= best.score) break;
    consider(candidates[4 * k], candidates[4 * k + 1], candidates[4 * k + 2]);
  }
  // Then the Voronoi vertex of the winner's three nearest outline points, spread apart: the centre of its cap
  // even where no candidate lay near it.
  for (let step = 0; step < refineSteps && Number.isFinite(best.score); step++) {
    const previous = best.score;
    const centre = spreadCircumcentre(mesh.vertices, best.x, best.y);
    const t = centre ? holding(mesh, scratch.stack, count, centre[0], centre[1]) : -1;
    if (centre && t >= 0) consider(centre[0], centre[1], t);
    if (best.score <= previous) break;
  }
  if (!Number.isFinite(best.score)) return { x: best.x, y: best.y, triangle: best.triangle };
  // Last, the score-weighted mean near the winner, with exact distances: continuous in the outline's samples.
  const allowed = (x: number, y: number) => Math.hypot(x - baseX, y - baseY) >= closest && !(body && Math.hypot(x - body.x, y - body.y) < body.closest);
  const search = { dx, dy, sizeWeight: 1 + capWeight, region: scratch.stack, count, allowed };
  return smoothCapCentre(mesh, segments, best.x, best.y, search) ?? { x: best.x, y: best.y, triangle: best.triangle };
}

/**
 * For an end-to-end path (no branch point to measure depth from): the centre of the shape's largest disc (its body)
 * when a limb sticks out of it towards this end, with the least distance from it that the joint keeps
 * ((1 − `maxDepth`) of the distance to the tip, as from a branch point), and the index in `path` of the path point
 * nearest it; null when that disc is this end's own cap, or the path does not pass through it.
 *
 * Why: the cap score favours big discs (a head's centre over a tuft on its rim), and where a short thin limb
 * leaves a big round body, the cap search walks back into the body (its widths grow, so two widths reach far),
 * and the body's centre outscores the limb's own cap: the end joint then sat at the body's centre. From a branch
 * point, `maxDepth` keeps the joint on the limb's side; with two ends only, the other end is no such guard, the
 * body's centre lying half way. The largest disc (the largest circumcircle of a mesh triangle that holds its own
 * centre: a circle inside the shape that no outline point visible from the triangle enters) is the body when the tip sticks out of it by more than the limb's width
 * where the path leaves the disc (a limb); otherwise it is this end's own cap (a dome, a snowman's lower ball, a
 * lollipop's head). Not the path's widest point: between two limbs close together the path cuts across the body,
 * well off its centre. A uniform bar never pushes a joint off its cap: the tip then lies over 3r from the disc's
 * centre, and the cap's centre, r from the tip, over half way.
 */
function bodyCentre(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], tip: LimbTip): { x: number; y: number; closest: number; index: number } | null {
  let body: Circle | null = null;
  for (let t = 0; t < mesh.triangles.length / 3; t++) {
    const circle = circumcircle(mesh, t);
    if (circle && (!body || circle.r > body.r) && triangleContains(mesh.vertices, mesh.triangles, t, circle.x, circle.y)) body = circle;
  }
  if (!body) return null;
  const p = axis.vertices;
  const { x, y, r: radius } = body;
  let index = -1;
  let nearest = radius;
  for (let i = 0; i < path.length; i++) {
    const d = Math.hypot(p[2 * path[i]] - x, p[2 * path[i] + 1] - y);
    if (d < nearest) {
      nearest = d;
      index = i;
    }
  }
  if (index < 0) return null;
  let exit = index + 1;
  while (exit < path.length && Math.hypot(p[2 * path[exit]] - x, p[2 * path[exit] + 1] - y) <= radius) exit++;
  if (exit >= path.length) return null;
  const limbWidth = 2 * clearance(mesh.vertices, p[2 * path[exit]], p[2 * path[exit] + 1]);
  const reach = Math.hypot(tip.x - x, tip.y - y);
  return reach - radius > limbWidth ? { x, y, closest: (1 - maxDepth) * reach, index } : null;
}

/**
 * Candidate cap centres, 4 numbers each (x, y, triangle, an upper bound of the distance to the outline): the
 * circumcentres of the region's triangles (moved into the triangle when outside; bound: the distance to one of
 * its corners) and the axis points from `path[back]` to the end (where no triangle has three corners on a round
 * cap, a chord's midpoint lies nearer its centre than any circumcentre; bound: twice the local width).
 */
function gatherCandidates(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], back: number, region: Int32Array, count: number): Float64Array {
  const { vertices, triangles } = mesh;
  const out = new Float64Array(4 * (count + path.length - back));
  let n = 0;
  for (let i = 0; i < count; i++) {
    const t = region[i];
    const [x, y] = placeBranchJoint(mesh, t);
    const a = 2 * triangles[3 * t];
    out[4 * n] = x;
    out[4 * n + 1] = y;
    out[4 * n + 2] = t;
    out[4 * n++ + 3] = Math.hypot(x - vertices[a], y - vertices[a + 1]);
  }
  for (let i = back; i < path.length; i++) {
    const v = path[i];
    const t = axis.vertexTriangles[v];
    if (t < 0) continue;
    out[4 * n] = axis.vertices[2 * v];
    out[4 * n + 1] = axis.vertices[2 * v + 1];
    out[4 * n + 2] = t;
    out[4 * n++ + 3] = 2 * axis.vertexWidths[v];
  }
  return out.subarray(0, 4 * n);
}

/** The best candidate so far and its cap score. */
interface Best {
  x: number;
  y: number;
  triangle: number;
  score: number;
}

/**
 * The limb's direction at its end: from the path point `capLength` local widths back to the end, the width being the
 * largest met on the way back (the end's own chord can be a narrow twig in a round cap, e.g. a spur to a disc
 * head's rim, whose direction says nothing); the tip's direction when the path gives none. `back` is the index
 * of that path point, never before `first` (the body a limb hangs from, `bodyCentre`: beyond it the path is another limb).
 */
function capDirection(axis: ChordalAxis, path: readonly number[], tip: LimbTip, first: number): { dx: number; dy: number; back: number } {
  const p = axis.vertices;
  const end = path[path.length - 1];
  let reach = axis.vertexWidths[end];
  let arc = 0;
  let i = path.length - 1;
  while (i > first && arc < capLength * reach) {
    arc += Math.hypot(p[2 * path[i]] - p[2 * path[i - 1]], p[2 * path[i] + 1] - p[2 * path[i - 1] + 1]);
    i--;
    reach = Math.max(reach, axis.vertexWidths[path[i]]);
  }
  const dx = p[2 * end] - p[2 * path[i]];
  const dy = p[2 * end + 1] - p[2 * path[i] + 1];
  const length = Math.hypot(dx, dy);
  return length > 0 ? { dx: dx / length, dy: dy / length, back: i } : { dx: tip.dx, dy: tip.dy, back: i };
}

/**
 * Floods the limb's end into `scratch.stack` and returns the count: the part of the mesh beyond path point
 * `path[back]` on the end's side (`findLimbTip`'s terminal region of the path cut there; cut at the first path
 * point when `back` is the branch point), or the terminal region of the whole path when the cut gives none.
 */
function limbEnd(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], back: number, scratch: FloodScratch): number {
  const cutAt = Math.max(back, 1);
  const cut = cutAt < path.length - 1 ? findLimbTip(axis, mesh, path.slice(0, cutAt + 1), scratch) : null;
  if (cut) return cut.regionCount;
  return findLimbTip(axis, mesh, path, scratch)?.regionCount ?? 0;
}

/**
 * The circumcentre of three outline vertices near (x, y): the nearest, the nearest at least half its distance r
 * from it, and the nearest at least r/2 from both (near-by samples would make the circle ill-conditioned); null
 * when there are no such three or they are collinear.
 */
function spreadCircumcentre(vertices: Float64Array, x: number, y: number): [number, number] | null {
  const a = nearestApart(vertices, x, y, -1, -1, 0);
  if (a < 0) return null;
  const spacing2 = ((vertices[a] - x) ** 2 + (vertices[a + 1] - y) ** 2) / 4;
  const b = nearestApart(vertices, x, y, a, -1, spacing2);
  const c = b < 0 ? -1 : nearestApart(vertices, x, y, a, b, spacing2);
  if (c < 0) return null;
  const ax = vertices[a];
  const ay = vertices[a + 1];
  const bx = vertices[b] - ax;
  const by = vertices[b + 1] - ay;
  const cx = vertices[c] - ax;
  const cy = vertices[c + 1] - ay;
  const d = 2 * (bx * cy - by * cx);
  if (d === 0) return null;
  const b2 = bx * bx + by * by;
  const c2 = cx * cx + cy * cy;
  return [ax + (cy * b2 - by * c2) / d, ay + (bx * c2 - cx * b2) / d];
}

/** Offset (2·id) of the outline vertex nearest (x, y) at a squared distance ≥ `spacing2` from vertices p and q (-1: none), or -1. */
function nearestApart(vertices: Float64Array, x: number, y: number, p: number, q: number, spacing2: number): number {
  let best = -1;
  let bestD2 = Infinity;
  for (let i = 0; i < vertices.length; i += 2) {
    const vx = vertices[i];
    const vy = vertices[i + 1];
    const d2 = (vx - x) * (vx - x) + (vy - y) * (vy - y);
    if (d2 >= bestD2) continue;
    if (p >= 0 && (vx - vertices[p]) ** 2 + (vy - vertices[p + 1]) ** 2 < spacing2) continue;
    if (q >= 0 && (vx - vertices[q]) ** 2 + (vy - vertices[q + 1]) ** 2 < spacing2) continue;
    best = i;
    bestD2 = d2;
  }
  return best;
}

/** A triangle holding (x, y) (edges included): one of the region's first, else any (a linear scan), else -1. */
function holding(mesh: TriMesh, region: Int32Array, count: number, x: number, y: number): number {
  const all = mesh.triangles.length / 3;
  for (let i = 0; i < count + all; i++) {
    const t = i < count ? region[i] : i - count;
    if (triangleContains(mesh.vertices, mesh.triangles, t, x, y)) return t;
  }
  return -1;
}

/** Distance from (x, y) to the nearest outline vertex: the radius of the largest disc centred there (up to sampling). */
function clearance(vertices: Float64Array, x: number, y: number): number {
  let nearest = Infinity;
  for (let i = 0; i < vertices.length; i += 2) {
    const ex = vertices[i] - x;
    const ey = vertices[i + 1] - y;
    const d2 = ex * ex + ey * ey;
    if (d2 < nearest) nearest = d2;
  }
  return Math.sqrt(nearest);
}
