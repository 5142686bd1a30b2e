import type { TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { blendShare } from './blendShare.ts';

/** Options of {@link tuneBlendBands}. */
export interface BandTuning {
  /** The largest turn each bone alone must take without folding a triangle, radians (> 0). */
  readonly maxTurn: number;
  /** ρ1 / ρ0 ratios tried, ascending (each > 1): the first that folds nothing is kept. */
  readonly ratios: readonly number[];
  /** How far ρ0 may be pushed out, in steps of one mesh spacing, when no ratio is clean. */
  readonly growSteps: number;
  /** Least ρ1 − ρ0, pixels. */
  readonly minBand: number;
  /** The mesh spacing, pixels. */
  readonly spacing: number;
  /**
   * Optional, per bone: 1 for a bone tuned after its subtree (a connector between branch points, shorter than its
   * part's border radius): its ρ0 then reaches past everything its descendants turn, instead of theirs past its band.
   */
  readonly deferred?: Uint8Array;
  /**
   * Optional, per bone: how many of its shortest tries to pass over (a compound pose folded its band); set to the
   * try kept.
   */
  readonly skip?: Int32Array;
}

/**
 * Chooses each bone's blend band (ρ0, ρ1) about its pivot as short as the mesh allows: the shortest band whose
 * angle blend, with the bone turned alone by ±`maxTurn`, inverts no triangle of the mesh, and which turns no
 * point that lies strictly inside an ancestor's band (so that compound poses keep areas too, see `bandReach`).
 *
 * Bones are tuned parents first: a bone's ρ0 is its part's border radius, pushed past the vertices of its part
 * that sit inside an ancestor's band. `deferred` bones (connectors) are tuned last, children first, and give
 * way instead: their ρ0 is pushed past everything their descendants turn (`descendantsReach`).
 *
 * Why a check rather than a formula: the continuous angle blend about a pivot has Jacobian determinant exactly 1
 * and cannot fold, but its piecewise-linear image can: a triangle spanning a twist angle θ at radius r bends by
 * about r·θ²/2 across its height, so thin contour triangles and triangles near the pivot (small r) fold first.
 * Where that happens depends on the mesh, so each bone's band is tried, shortest first (a short band makes the
 * limb beyond it follow its bone; the twist's shear grows as 1.5·turn / ln(ρ1/ρ0), so the shortest ratio bounds
 * the stretch), and widened (a larger ratio, then ρ0 pushed out by a mesh spacing) until the turn is clean.
 * Only bone k's level moves in that test (the vertices of k's part and below, twisted by k's share about its
 * pivot), which is exactly what `skinVertices` does for a single-bone turn. Bones whose band never comes clean
 * keep the widest band tried.
 * @param mesh The deformation mesh (image pixels).
 * @param labels Per mesh vertex, its bone label or -1 (the root's own part).
 * @param pivots Per bone, its head joint `[x, y]`, image pixels (at least `2 · boneCount` numbers).
 * @param hierarchy The bone hierarchy.
 * @param inner ρ0 per bone, pixels (the part's border radius): updated in place where pushed out.
 * @param tuning See {@link BandTuning}.
 * @returns ρ1 per bone, pixels (> ρ0).
 * @example const outer = tuneBlendBands(mesh, labels, pivots, h, inner, { maxTurn: 1.8, ratios: [1.6, 2, 3], growSteps: 3, minBand: 12, spacing: 4 })
 */
export function tuneBlendBands(mesh: TriMesh, labels: Int32Array, pivots: Float64Array, hierarchy: BoneHierarchy, inner: Float64Array, tuning: BandTuning): Float64Array {
  const boneCount = hierarchy.boneHead.length;
  const outer = new Float64Array(boneCount);
  const below = new Uint8Array(boneCount);
  const vertexCount = labels.length;
  const moving = new Uint8Array(vertexCount);
  const posed = Float64Array.from(mesh.vertices);
  const order = [...hierarchy.order].filter((k) => !tuning.deferred?.[k]);
  for (let i = hierarchy.order.length - 1; i >= 0; i--) if (tuning.deferred?.[hierarchy.order[i]]) order.push(hierarchy.order[i]);
  for (const k of order) {
    markSubtree(hierarchy, k, below);
    for (let v = 0; v < vertexCount; v++) moving[v] = labels[v] >= 0 && below[labels[v]] ? 1 : 0;
    let rho0 = Math.max(inner[k], bandReach(mesh.vertices, moving, pivots, hierarchy, k, inner, outer));
    if (tuning.deferred?.[k]) rho0 = Math.max(rho0, descendantsReach(mesh.vertices, labels, moving, pivots, hierarchy, k, inner));
    shortestClean(mesh, moving, pivots, k, rho0, inner, outer, tuning, posed);
    for (let v = 0; v < vertexCount; v++) if (moving[v]) { posed[2 * v] = mesh.vertices[2 * v]; posed[2 * v + 1] = mesh.vertices[2 * v + 1]; }
  }
  return outer;
}

/** Sets bone k's band to the first try from ρ0 = `rho0` on whose ±maxTurn single turn folds nothing (else the last). */
function shortestClean(mesh: TriMesh, moving: Uint8Array, pivots: Float64Array, k: number, rho0: number, inner: Float64Array, outer: Float64Array, tuning: BandTuning, posed: Float64Array): void {
  const triangles = touching(mesh.triangles, moving);
  // The tries in order: every ratio at ρ0, then every ratio at ρ0 + one spacing, ...; `skip` passes the first ones.
  const count = tuning.ratios.length;
  const tries = (tuning.growSteps + 1) * count;
  for (let n = Math.min(tuning.skip?.[k] ?? 0, tries - 1); n < tries; n++) {
    const a = rho0 + Math.floor(n / count) * tuning.spacing;
    inner[k] = a;
    outer[k] = Math.max(a * tuning.ratios[n % count], a + tuning.minBand);
    if (tuning.skip) tuning.skip[k] = n;
    if (clean(mesh, triangles, moving, pivots[2 * k], pivots[2 * k + 1], a, outer[k], tuning.maxTurn, posed)) break;
  }
}

/**
 * For a deferred bone (a connector between branch points, tuned after its subtree): the farthest vertex of its
 * part that a descendant turns (beyond that descendant's ρ0) lies from k's pivot. k's share stays 0 up to there,
 * so k's band holds no point a deeper level turns: the limbs below keep their short bands, and the connector,
 * whose own stretch lies inside its part's border anyway, turns only what lies beyond them.
 */
function descendantsReach(rest: Float64Array, labels: Int32Array, moving: Uint8Array, pivots: Float64Array, hierarchy: BoneHierarchy, k: number, inner: Float64Array): number {
  let reach = 0;
  for (let v = 0; v < moving.length; v++) {
    if (!moving[v]) continue;
    const x = rest[2 * v];
    const y = rest[2 * v + 1];
    for (let d = labels[v]; d >= 0 && d !== k; d = hierarchy.boneParent[d]) {
      if (Math.hypot(x - pivots[2 * d], y - pivots[2 * d + 1]) > inner[d]) {
        reach = Math.max(reach, Math.hypot(x - pivots[2 * k], y - pivots[2 * k + 1]));
        break;
      }
    }
  }
  return reach;
}

/**
 * How far from k's pivot k's share must stay 0 so that no point is turned by k while inside an ancestor's band.
 *
 * `skinVertices` maps p ↦ T_base ∘ R(c_1, s_1 Δ_1) ∘ R(c_2, s_2 Δ_2) … (p) with every share read at the rest
 * point. Level i's twist keeps areas where its share's gradient (radial about c_i) is orthogonal to the
 * point's tangential motion about c_i, which holds when the deeper levels have not moved the point (s_j = 0
 * for j deeper) or the share is flat there (the point inside ρ0 or beyond ρ1). So k turns nothing strictly
 * inside an ancestor's band (ρ0 < |p − c_A| < ρ1): its ρ0 reaches past every such vertex of its part. A vertex
 * inside an ancestor's ρ0 (the ancestor does not move it) does not push k out: k twists it about its own rest
 * pivot alone, which keeps areas too.
 */
function bandReach(rest: Float64Array, moving: Uint8Array, pivots: Float64Array, hierarchy: BoneHierarchy, k: number, inner: Float64Array, outer: Float64Array): number {
  let reach = 0;
  for (let v = 0; v < moving.length; v++) {
    if (!moving[v]) continue;
    const x = rest[2 * v];
    const y = rest[2 * v + 1];
    for (let a = hierarchy.boneParent[k]; a >= 0; a = hierarchy.boneParent[a]) {
      const r = Math.hypot(x - pivots[2 * a], y - pivots[2 * a + 1]);
      if (r > inner[a] && r < outer[a]) {
        reach = Math.max(reach, Math.hypot(x - pivots[2 * k], y - pivots[2 * k + 1]));
        break;
      }
    }
  }
  return reach;
}

/** Marks bone k and its descendants in `below` (cleared first). */
function markSubtree(hierarchy: BoneHierarchy, k: number, below: Uint8Array): void {
  below.fill(0);
  below[k] = 1;
  for (let i = 0; i < hierarchy.order.length; i++) {
    const b = hierarchy.order[i];
    if (hierarchy.boneParent[b] >= 0 && below[hierarchy.boneParent[b]]) below[b] = 1;
  }
}

/** Ids of the triangles with a vertex in the set. */
function touching(triangles: Uint32Array, inSet: Uint8Array): Uint32Array {
  const out: number[] = [];
  for (let t = 0; t < triangles.length; t += 3) if (inSet[triangles[t]] || inSet[triangles[t + 1]] || inSet[triangles[t + 2]]) out.push(t / 3);
  return Uint32Array.from(out);
}

/** True when twisting the set by ±turn with the band (a, b) about (px, py) inverts none of `triangles`. */
function clean(mesh: TriMesh, triangles: Uint32Array, moving: Uint8Array, px: number, py: number, a: number, b: number, turn: number, posed: Float64Array): boolean {
  const rest = mesh.vertices;
  for (const sign of [1, -1]) {
    for (let v = 0; v < moving.length; v++) {
      if (!moving[v]) continue;
      const dx = rest[2 * v] - px;
      const dy = rest[2 * v + 1] - py;
      const angle = sign * turn * blendShare(Math.hypot(dx, dy), a, b);
      const cos = Math.cos(angle);
      const sin = Math.sin(angle);
      posed[2 * v] = px + cos * dx - sin * dy;
      posed[2 * v + 1] = py + sin * dx + cos * dy;
    }
    for (let i = 0; i < triangles.length; i++) if (!(twiceArea(posed, mesh.triangles, triangles[i]) > 0)) return false;
  }
  return true;
}

/** Twice the signed area of triangle t, positive for the mesh's counter-clockwise-on-screen order. */
function twiceArea(p: Float64Array, triangles: Uint32Array, t: number): number {
  const a = triangles[3 * t];
  const b = triangles[3 * t + 1];
  const c = triangles[3 * t + 2];
  return (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]) - (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1]);
}
