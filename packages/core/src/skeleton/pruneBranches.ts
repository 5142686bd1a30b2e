import type { ChordalAxis, TriMesh } from '../types.ts';
import type { AxisBranches, Branch } from './traceBranches.ts';
import type { DualSubtreeAreas } from './dualSubtreeAreas.ts';
import { circumcircle, type Circle } from './circumcircle.ts';
import { signedClearance } from '../math/outlineSegments.ts';
import { areaBeyond } from './areaBeyond.ts';
import { chordOfVertex } from './chordOfVertex.ts';
import { findLimbTip, type FloodScratch } from './findLimbTip.ts';
import { mergeFlatEnds } from './mergeFlatEnds.ts';
import { isBodyCorner } from './isBodyCorner.ts';
import { linkOutline, type OutlineLinks } from './linkOutline.ts';

/** The two thresholds of significance pruning (see `SkeletonOptions`). */
export interface PruneSettings {
  /** A terminal branch whose points and tip all lie within this many local radii of its branch point is pruned. */
  readonly minBranchRatio: number;
  /** A terminal branch whose side of the shape holds less than this fraction of the shape's area is pruned. */
  readonly minAreaRatio: number;
  /** With a mesh: a terminal branch reaching this many radii beyond its branch point's disc is kept though the reach test would prune it. */
  readonly minProtrusion: number;
}

/** What the mesh tells pruning: subtree areas and flood scratch. Absent for an axis without a usable mesh. */
export interface PruneMesh {
  readonly mesh: TriMesh;
  readonly areas: DualSubtreeAreas;
  readonly scratch: FloodScratch;
  /** The mesh's outline segments (`outlineSegments`), computed on the first call and shared by every later one. */
  readonly outline: () => Float64Array;
}

/**
 * Prunes insignificant terminal branches, least significant first, merging the two branches left at a branch
 * point that drops to degree 2; returns the node degree of every axis vertex afterwards (0 for path points).
 *
 * A terminal branch runs from a branch point B (degree >= 3) to an end E (degree 1), T being the limb's tip
 * (`findLimbTip`: the axis stops short of the outline). It is insignificant when
 * - the area beyond B's edge on the branch's side (its triangles, terminal region included) is below
 *   `minAreaRatio` of the shape's area: removing it changes the shape little (a finger, a jag of the outline); or
 * - it neither reaches out from B nor sticks out of the body:
 *   - reach: the largest distance from B to T or to any of its axis points is below `minBranchRatio · R`, R being
 *     the radius of B's disc D (below; half the local width at B, `vertexWidths`, where B has no disc): the branch
 *     stays within the shape's local disc at B dilated a little, so it is a bump of the outline, not a part;
 *   - protrusion: with D the disc of B's junction triangle (its circumcircle, Teddy's disc of the body where the
 *     limbs meet; `junctionDisc`) of radius r, the farthest that T or any of its axis points lies beyond D is
 *     below `minProtrusion · r`.
 *   The reach test alone misses a short limb on a wide body: bunny1_stand's stubby feet reach 0.46–0.74 of the
 *   bound (and its ears 0.82–0.84, both kept by protrusion, 1.15–3.05). R is the disc's radius because the disc
 *   moves with the shape (its radius changes by under 1 px when a sprite is scaled ×2); half the junction
 *   triangle's mean edge, the R used first, moved with the outline's samples (the feet scored 0.81–1.02 against
 *   it, and which foot survived, or whether ladyBug_walk's head bump did, turned on the scale). On the shared
 *   sprites real limbs stick out by 0.40 r or more, while bumps and the corners of round bodies stick out by
 *   0.29 r at most, at ×1 and ×2 alike.
 * Significance is the smaller of the area score (areaFraction / minAreaRatio) and the larger of the reach score
 * (reach / (minBranchRatio · R)) and the protrusion score (protrusion / (minProtrusion · r)); below 1 prunes.
 * Pruning never takes a branch point below degree 2, so a limb is never removed whole because of its own twigs:
 * of two twigs forking at a limb's tip the weaker goes, and the other then continues the limb. Then two twigs
 * that are the corners of one straight end (a fan tail) are both removed and the limb ends at their fork
 * (`mergeFlatEnds`). Last, twigs into corners of the body's own outline (a triangle dress's hem corners, a V's
 * apex: `isBodyCorner`) are pruned the same way, nearest tip first.
 *
 * @param axis The chordal axis.
 * @param traced The branches (mutated: pruned and merged ones get `alive = false`, merged ones are appended).
 * @param settings The thresholds.
 * @param meshInfo The mesh, its subtree areas and scratch; null disables tips and the area test.
 * @example const degree = pruneBranches(axis, traced, { minBranchRatio: 1.5, minAreaRatio: 0.01, minProtrusion: 0.35 }, meshInfo)
 */
export function pruneBranches(
  axis: ChordalAxis,
  traced: AxisBranches,
  settings: PruneSettings,
  meshInfo: PruneMesh | null,
): Int32Array {
  const { branches } = traced;
  const degree = new Int32Array(traced.degree.length);
  const incident = new Map<number, number[]>();
  const attach = (node: number, id: number) => {
    const list = incident.get(node);
    if (list) list.push(id);
    else incident.set(node, [id]);
  };
  branches.forEach((branch, id) => {
    const first = branch.path[0];
    const last = branch.path[branch.path.length - 1];
    degree[first]++;
    degree[last]++;
    attach(first, id);
    attach(last, id);
  });
  const outline = () => meshInfo!.outline();
  /** Prunes, least score first, every terminal branch `score` rates below 1, merging at branch points left with two. */
  const pruneWhere = (score: (path: readonly number[]) => number) => {
    const candidates: { id: number; base: number; score: number }[] = [];
    const consider = (id: number) => {
      const oriented = terminalPath(branches[id], degree);
      if (!oriented) return;
      const value = score(oriented);
      if (value < 1) candidates.push({ id, base: oriented[0], score: value });
    };
    for (let id = 0; id < branches.length; id++) consider(id);
    for (;;) {
      let pick = -1;
      for (let i = 0; i < candidates.length; i++) {
        const c = candidates[i];
        if (!branches[c.id].alive || degree[c.base] < 3) continue;
        if (pick < 0 || c.score < candidates[pick].score) pick = i;
      }
      if (pick < 0) break;
      const { id, base } = candidates[pick];
      const branch = branches[id];
      branch.alive = false;
      degree[branch.path[0]]--;
      degree[branch.path[branch.path.length - 1]]--;
      if (degree[base] !== 2) continue;
      const merged = mergeAt(base, incident.get(base) ?? [], branches);
      if (merged === null) continue;
      degree[base] = 0;
      const newId = branches.push(merged) - 1;
      attach(merged.path[0], newId);
      attach(merged.path[merged.path.length - 1], newId);
      consider(newId);
    }
  };
  pruneWhere((path) => significance(axis, path, settings, meshInfo, outline));
  if (meshInfo) {
    const links = linkOutline(meshInfo.mesh);
    mergeFlatEnds(axis, meshInfo.mesh, links, branches, incident, degree);
    const corner = (path: readonly number[]) => cornerScore(axis, meshInfo, links, path, outline);
    /** Whether another live branch at the twig's branch point is a part: not a terminal twig into a corner. */
    const partBeside = (path: readonly number[]) =>
      (incident.get(path[0]) ?? []).some((id) => {
        if (!branches[id].alive) return false;
        const other = terminalPath(branches[id], degree);
        if (other === null) return true;
        return other[other.length - 1] !== path[path.length - 1] && !(corner(other) < 1);
      });
    // A branch point whose every branch is a corner (a lone triangle) has no part to keep: it is left whole.
    pruneWhere((path) => {
      const score = corner(path);
      return score < 1 && !partBeside(path) ? Infinity : score;
    });
  }
  return degree;
}

/** Below 1 when the twig is a corner of the body (`isBodyCorner`), lower the nearer its tip; else Infinity. */
function cornerScore(axis: ChordalAxis, meshInfo: PruneMesh, links: OutlineLinks, path: readonly number[], outline: () => Float64Array): number {
  const { mesh } = meshInfo;
  const tip = findLimbTip(axis, mesh, path, meshInfo.scratch);
  const disc = junctionDisc(mesh, axis.vertexTriangles[path[0]], outline);
  if (!tip || !disc) return Infinity;
  const base: [number, number] = [axis.vertices[2 * path[0]], axis.vertices[2 * path[0] + 1]];
  if (!isBodyCorner(mesh, links, tip.vertex, base, disc)) return Infinity;
  const reach = len(tip.x - base[0], tip.y - base[1]) / disc.r;
  return reach / (1 + reach);
}

/** The branch's path from its branch point to its end when it is terminal (end degree 1, other >= 3), else null. */
function terminalPath(branch: Branch, degree: Int32Array): number[] | null {
  const { path } = branch;
  const first = path[0];
  const last = path[path.length - 1];
  if (!branch.alive || first === last) return null;
  if (degree[last] === 1 && degree[first] >= 3) return path;
  if (degree[first] === 1 && degree[last] >= 3) return path.slice().reverse();
  return null;
}

/** Significance of a terminal branch given base → end; below 1 means insignificant (see `pruneBranches`). */
function significance(
  axis: ChordalAxis,
  path: readonly number[],
  settings: PruneSettings,
  meshInfo: PruneMesh | null,
  outline: () => Float64Array,
): number {
  const p = axis.vertices;
  const base = path[0];
  const bx = p[2 * base];
  const by = p[2 * base + 1];
  let reach = 0;
  for (const v of path) reach = Math.max(reach, len(p[2 * v] - bx, p[2 * v + 1] - by));
  const width = axis.vertexWidths[base] / 2;
  if (!meshInfo) return width > 0 ? reach / (settings.minBranchRatio * width) : Infinity;
  let areaScore = Infinity;
  const area = sideArea(axis, meshInfo, base, path[1]);
  if (Number.isFinite(area) && meshInfo.areas.total > 0) areaScore = area / meshInfo.areas.total / settings.minAreaRatio;
  const tip = findLimbTip(axis, meshInfo.mesh, path, meshInfo.scratch);
  if (tip) reach = Math.max(reach, len(tip.x - bx, tip.y - by));
  const disc = junctionDisc(meshInfo.mesh, axis.vertexTriangles[base], outline);
  // R: the disc's radius, which moves with the shape, not with where the outline's samples fall (half the junction
  // triangle's mean edge does: ladyBug_walk's head bump scored 1.03 at ×1 and 0.84 at ×2 against it).
  const radius = disc ? disc.r : width;
  const tipReachScore = radius > 0 ? reach / (settings.minBranchRatio * radius) : Infinity;
  if (!disc || areaScore < 1 || tipReachScore >= 1) return Math.min(areaScore, tipReachScore);
  let protrusion = tip ? len(tip.x - disc.x, tip.y - disc.y) - disc.r : -Infinity;
  for (const v of path) protrusion = Math.max(protrusion, len(p[2 * v] - disc.x, p[2 * v + 1] - disc.y) - disc.r);
  const protrusionScore = protrusion / (settings.minProtrusion * disc.r);
  return Math.min(areaScore, Math.max(tipReachScore, protrusionScore));
}

/**
 * Teddy's disc of the body at a branch point: the circumcircle of its junction triangle, the empty circle through
 * three outline points, so it depends on the shape, not on where the outline's samples fall (its radius changes by
 * under 1 px when a sprite is scaled ×2, where the triangle's edge lengths change by several). Null when the
 * triangle is degenerate or the circle is not inside the shape (its centre less than half its radius from the
 * outline, `outline()` giving the boundary segments): no disc to measure against.
 */
function junctionDisc(mesh: TriMesh, triangle: number, outline: () => Float64Array): Circle | null {
  if (triangle < 0) return null;
  const circle = circumcircle(mesh, triangle);
  if (!circle || !(circle.r > 0)) return null;
  const clearance = signedClearance(outline(), circle.x, circle.y);
  if (clearance < circle.r / 2) return null;
  return { x: circle.x, y: circle.y, r: Math.min(circle.r, clearance) };
}

/** Area beyond the edge of the base's triangle that the branch leaves through (its first axis point's chord); NaN if unknown. */
function sideArea(axis: ChordalAxis, meshInfo: PruneMesh, base: number, next: number): number {
  const baseTriangle = axis.vertexTriangles[base];
  const chord = chordOfVertex(axis, meshInfo.mesh, next);
  if (baseTriangle < 0 || chord === null) return Number.NaN;
  const across = meshInfo.mesh.neighbors[3 * chord.triangle + chord.edge];
  if (chord.triangle === baseTriangle) return areaBeyond(meshInfo.areas, baseTriangle, across);
  if (across === baseTriangle) return areaBeyond(meshInfo.areas, baseTriangle, chord.triangle);
  return Number.NaN;
}

/**
 * Joins the two live branches left at `node` into one through it, marking them dead; null when the two are one
 * loop (a node whose only branch leaves and returns: it stays a node).
 */
function mergeAt(node: number, ids: readonly number[], branches: Branch[]): Branch | null {
  const live = ids.filter((id) => branches[id].alive);
  if (live.length !== 2 || live[0] === live[1]) return null;
  const first = branches[live[0]];
  const second = branches[live[1]];
  // Orient first to end at the node and second to start there.
  const into = first.path[first.path.length - 1] === node ? first.path : first.path.slice().reverse();
  const out = second.path[0] === node ? second.path : second.path.slice().reverse();
  first.alive = false;
  second.alive = false;
  return { path: into.concat(out.slice(1)), alive: true };
}

/** Length of (x, y); cheaper than Math.hypot in hot loops. */
function len(x: number, y: number): number {
  return Math.sqrt(x * x + y * y);
}
