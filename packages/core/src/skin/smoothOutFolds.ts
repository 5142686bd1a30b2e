import type { Untangling } from './untangleTriangles.ts';

/**
 * Rings of vertices round the folded triangles first let move; each try that leaves a fold doubles them. The
 * shared characters' folds need 4 (most) to 32 (a head turned 90° about a neck deep in the chest).
 */
const FIRST_RINGS = 4;
/** Most tries, each with twice the rings of the one before (4, 8, 16, 32), while each undoes some fold. */
const TRIES = 4;
/** A try stops once every triangle round the region keeps this share of its rest area (as `untangleTriangles`' floor). */
const KEPT_SHARE = 0.05;
/** A vertex counts as still when it moves less than this (pixels) in a sweep: it is skipped while its triangles' vertices are still too. */
const SETTLED_MOVE = 0.01;
/** Most Gauss-Seidel sweeps over the region per try. */
const SWEEPS = 30;
/**
 * Most vertex relaxations per call, per mesh vertex: a bound on a frame's cost where folds cannot all go. The
 * hardest fold a single limb's turn makes on the shared characters (char1's head turned 90°) takes 15 per vertex.
 * Figures crumpled by every bone turned up to 150° took up to 244–349 ms on char1's 2,915 vertices, 104–190 ms with
 * the bound (`bench/jointedFolds.report.ts`, noisy); 240 compound poses within ±90° keep 58 folded triangles, 54 unbounded.
 */
const WORK_PER_VERTEX = 30;
/** Newton steps per vertex per sweep. */
const NEWTON_STEPS = 3;
/** Halvings of a Newton step before a vertex gives up for the sweep. */
const HALVINGS = 12;
/**
 * Escobar et al.'s ε: δ² = ε·(ε − least normalised area) while some area is below ε, else δ = 0 (the energy is
 * then a barrier: no vertex move can fold a triangle).
 */
const EPSILON = 1e-3;

/**
 * Unfolds a tangled patch of a posed mesh, which no single vertex's move undoes (`untangleTriangles` calls it where
 * its local moves leave folds): the movable vertices within a few rings of the folded triangles are relaxed
 * together by simultaneous untangling and smoothing (Escobar, Rodríguez, Montenegro, Montero, González-Yuste
 * 2003), with a size term. Each triangle t costs
 *
 *   (‖Jₜ‖² + σₜ² + 1) / (2·h(σₜ)),   h(σ) = (σ + √(σ² + 4δ²)) / 2,
 *
 * where Jₜ maps its rest edges to its posed ones and σₜ = det Jₜ: the first term is least for a similar triangle,
 * the second for its rest area, and h keeps the cost finite for a folded one (δ > 0 while any is folded), so the
 * relaxation can pass through folds to a state without. Minimised one vertex at a time by damped Newton steps
 * with backtracking. The region starts at `FIRST_RINGS` rings and doubles while folds are left and each try
 * leaves fewer or more of them than the one before (not as many: then it is stuck).
 *
 * Why: the local moves undo a fold only where one vertex's ring allows it; where a limb turned about a pivot deep
 * in the body presses a band together, a whole patch is tangled and must move as one. Why by hand: no npm package
 * untangles a 2D mesh. A try that leaves more folded triangles than before is undone, so the count never grows.
 * Unmovable and held vertices never move. The work is bounded: at most `WORK_PER_VERTEX` vertex relaxations per
 * mesh vertex in all (a crumpled figure's frame stays under a few hundred milliseconds).
 * @param untangling From `precomputeUntangling` (its scratch is overwritten).
 * @param posed Posed vertices `[x0, y0, ...]`, image pixels, changed in place.
 * @param held Optional, per vertex: 1 where a movable vertex must stay this time.
 * @returns How many triangles are still folded.
 * @example const left = smoothOutFolds(skin.untangling, posed)
 */
export function smoothOutFolds(untangling: Untangling, posed: Float64Array, held?: Uint8Array): number {
  const start = countFolded(untangling, posed);
  if (start === 0) return 0;
  let best = start;
  let rings = FIRST_RINGS;
  let budget = WORK_PER_VERTEX * (posed.length >> 1);
  for (let attempt = 0; attempt < TRIES && best > 0 && budget > 0; attempt++, rings *= 2) {
    const size = collectRegion(untangling, posed, rings, held);
    const { region, saved } = untangling.smoothing;
    for (let i = 0; i < size; i++) {
      saved[2 * i] = posed[2 * region[i]];
      saved[2 * i + 1] = posed[2 * region[i] + 1];
    }
    const { movedIn } = untangling.smoothing;
    for (let i = 0; i < size; i++) movedIn[region[i]] = 0;
    for (let sweep = 1; sweep <= SWEEPS && budget > 0; sweep++) {
      const least = leastAreaShare(untangling, posed, size);
      if (least >= KEPT_SHARE) break;
      const delta2 = least < EPSILON ? EPSILON * (EPSILON - least) : 0;
      for (let i = 0; i < size; i++) {
        const v = region[i];
        if (isSettled(untangling, v, sweep)) continue;
        budget--;
        if (relaxVertex(untangling, posed, v, delta2) > SETTLED_MOVE * SETTLED_MOVE) movedIn[v] = sweep;
      }
    }
    for (let i = 0; i < size; i++) movedIn[region[i]] = -1;
    const folded = countFolded(untangling, posed);
    if (folded > best) {
      for (let i = 0; i < size; i++) {
        posed[2 * region[i]] = saved[2 * i];
        posed[2 * region[i] + 1] = saved[2 * i + 1];
      }
    }
    // A try that left as many folds as before ends the search: a wider region helps a patch that is being
    // untangled, or one the try tangled worse (undone above), not one that is stuck (a sliver between pinned cores:
    // char1's head turned 40–90° took 43 % fewer vertex moves so, and kept its folds).
    if (folded === best) break;
    best = Math.min(best, folded);
  }
  return best;
}

/** Whether neither v nor a vertex of its triangles moved more than `SETTLED_MOVE` in this sweep or the one before. */
function isSettled({ triangles, corners, smoothing }: Untangling, v: number, sweep: number): boolean {
  const { movedIn } = smoothing;
  if (movedIn[v] >= sweep - 1) return false;
  for (let k = corners.starts[v]; k < corners.starts[v + 1]; k++) {
    const base = corners.corners[k] - (corners.corners[k] % 3);
    if (movedIn[triangles[base]] >= sweep - 1 || movedIn[triangles[base + 1]] >= sweep - 1 || movedIn[triangles[base + 2]] >= sweep - 1) return false;
  }
  return true;
}

/** Twice the signed area of triangle t in `p`. */
function doubledArea(triangles: Uint32Array, p: Float64Array, t: number): number {
  const a = triangles[3 * t];
  const b = triangles[3 * t + 1];
  const c = triangles[3 * t + 2];
  return (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1]) - (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]);
}

/** How many triangles of the mesh are folded (area of the other sign than at rest, or 0). */
function countFolded({ triangles, orientation }: Untangling, posed: Float64Array): number {
  let folded = 0;
  for (let t = 0; t < orientation.length; t++) if (!(orientation[t] * doubledArea(triangles, posed, t) > 0)) folded++;
  return folded;
}

/**
 * Lists in `smoothing.region` the movable vertices not held within `rings` edge rings of a folded triangle's vertices
 * (the rings spread through held vertices too) and returns how many.
 */
function collectRegion(untangling: Untangling, posed: Float64Array, rings: number, held: Uint8Array | undefined): number {
  const { triangles, corners, movable, orientation, smoothing } = untangling;
  const { reached, spread, region } = smoothing;
  let count = 0;
  for (let t = 0; t < orientation.length; t++) {
    if (orientation[t] * doubledArea(triangles, posed, t) > 0) continue;
    for (let i = 0; i < 3; i++) {
      const v = triangles[3 * t + i];
      if (!reached[v]) {
        reached[v] = 1;
        spread[count++] = v;
      }
    }
  }
  for (let ring = 0, from = 0; ring < rings; ring++) {
    const to = count;
    for (let s = from; s < to; s++) {
      const v = spread[s];
      for (let k = corners.starts[v]; k < corners.starts[v + 1]; k++) {
        const base = corners.corners[k] - (corners.corners[k] % 3);
        for (let i = 0; i < 3; i++) {
          const w = triangles[base + i];
          if (!reached[w]) {
            reached[w] = 1;
            spread[count++] = w;
          }
        }
      }
    }
    from = to;
  }
  let size = 0;
  for (let s = 0; s < count; s++) {
    reached[spread[s]] = 0;
    if (movable[spread[s]] && !held?.[spread[s]]) region[size++] = spread[s];
  }
  // Relaxed in vertex-id order, not in the order the rings reached them: the results measured (every limb at ±90°
  // unfolded) were with this order, and Gauss–Seidel's outcome on a tangle depends on it.
  region.subarray(0, size).sort();
  return size;
}

/** The least posed area, as a share of its rest area, of the triangles round the region's vertices. */
function leastAreaShare({ triangles, corners, smoothing }: Untangling, posed: Float64Array, size: number): number {
  let least = Infinity;
  for (let i = 0; i < size; i++) {
    const v = smoothing.region[i];
    for (let k = corners.starts[v]; k < corners.starts[v + 1]; k++) {
      const t = (corners.corners[k] / 3) | 0;
      least = Math.min(least, doubledArea(triangles, posed, t) / smoothing.restArea[t]);
    }
  }
  return least;
}

/**
 * The cost of v's triangles with v at (x, y); with `derivatives`, also its gradient and Hessian in (x, y), as
 * [gx, gy, hxx, hxy, hyy]. Infinity where a triangle's h(σ) is not positive (a fold while δ = 0). Without
 * `derivatives`, a partial sum at least `limit` is returned as soon as it is reached (the caller only compares).
 */
function vertexCost(untangling: Untangling, posed: Float64Array, v: number, x: number, y: number, delta2: number, derivatives: Float64Array | null, limit = Infinity): number {
  const { triangles, corners, smoothing } = untangling;
  const inverse = smoothing.cornerInverse;
  let cost = 0;
  let gx = 0;
  let gy = 0;
  let hxx = 0;
  let hxy = 0;
  let hyy = 0;
  for (let k = corners.starts[v]; k < corners.starts[v + 1]; k++) {
    const corner = corners.corners[k];
    const base = corner - (corner % 3);
    const a = triangles[base + ((corner - base + 1) % 3)];
    const b = triangles[base + ((corner - base + 2) % 3)];
    // R⁻¹ = [[p, q], [r, s]] for the rest edges R = [a − v, b − v] (columns).
    const p = inverse[4 * corner];
    const q = inverse[4 * corner + 1];
    const r = inverse[4 * corner + 2];
    const s = inverse[4 * corner + 3];
    const ax = posed[2 * a];
    const ay = posed[2 * a + 1];
    const bx = posed[2 * b];
    const by = posed[2 * b + 1];
    // J = [a − v, b − v]·R⁻¹ = M − v·wᵀ: affine in v.
    const m11 = ax * p + bx * r;
    const m21 = ay * p + by * r;
    const m12 = ax * q + bx * s;
    const m22 = ay * q + by * s;
    const w1 = p + r;
    const w2 = q + s;
    const j11 = m11 - x * w1;
    const j21 = m21 - y * w1;
    const j12 = m12 - x * w2;
    const j22 = m22 - y * w2;
    const norm2 = j11 * j11 + j21 * j21 + j12 * j12 + j22 * j22;
    const sigma = j11 * j22 - j12 * j21;
    const root = Math.sqrt(sigma * sigma + 4 * delta2);
    const h = (sigma + root) / 2;
    if (!(h > 0)) return Infinity;
    const top = norm2 + sigma * sigma + 1;
    cost += top / (2 * h);
    if (!derivatives) {
      // Every term is positive: once past `limit` the sum can only grow.
      if (cost >= limit) return cost;
      continue;
    }
    // cost = top·g(σ) with g = 1/(2h); ∇‖J‖² = 2(|w|²v − Mw); σ is linear in v with gradient (sx, sy).
    const ww = w1 * w1 + w2 * w2;
    const nx = 2 * (ww * x - (m11 * w1 + m12 * w2));
    const ny = 2 * (ww * y - (m21 * w1 + m22 * w2));
    // det R⁻¹ = 1 / det R.
    const inverseDet = p * s - q * r;
    const sx = (ay - by) * inverseDet;
    const sy = (bx - ax) * inverseDet;
    const h1 = (1 + sigma / root) / 2;
    const h2 = (2 * delta2) / (root * root * root);
    const g0 = 1 / (2 * h);
    const g1 = -h1 / (2 * h * h);
    const g2 = (2 * h1 * h1 - h * h2) / (2 * h * h * h);
    // d(top)/dσ = 2σ (the size term); the σ-part of the cost is f(σ) = (σ² + 1)·g plus ‖J‖²·g.
    const f1 = 2 * sigma * g0 + (sigma * sigma + 1) * g1 + norm2 * g1;
    const f2 = 2 * g0 + 4 * sigma * g1 + (sigma * sigma + 1) * g2 + norm2 * g2;
    gx += nx * g0 + f1 * sx;
    gy += ny * g0 + f1 * sy;
    hxx += 2 * ww * g0 + 2 * nx * g1 * sx + f2 * sx * sx;
    hyy += 2 * ww * g0 + 2 * ny * g1 * sy + f2 * sy * sy;
    hxy += (nx * sy + ny * sx) * g1 + f2 * sx * sy;
  }
  if (derivatives) {
    derivatives[0] = gx;
    derivatives[1] = gy;
    derivatives[2] = hxx;
    derivatives[3] = hxy;
    derivatives[4] = hyy;
  }
  return cost;
}

/** A few damped Newton steps on v's cost, each backtracked until the cost drops; returns the squared distance v moved, pixels². */
function relaxVertex(untangling: Untangling, posed: Float64Array, v: number, delta2: number): number {
  const derivatives = untangling.smoothing.derivatives;
  const startX = posed[2 * v];
  const startY = posed[2 * v + 1];
  for (let step = 0; step < NEWTON_STEPS; step++) {
    const x = posed[2 * v];
    const y = posed[2 * v + 1];
    const cost = vertexCost(untangling, posed, v, x, y, delta2, derivatives);
    if (!Number.isFinite(cost)) break;
    const [gx, gy, hxx, hxy, hyy] = derivatives;
    // Shift the Hessian by its most negative eigenvalue (and a little) where it is not positive definite.
    const shift = hxx * hyy - hxy * hxy > 0 && hxx + hyy > 0 ? 0 : Math.abs(Math.min(hxx, hyy)) + Math.hypot(hxx - hyy, 2 * hxy) + 1e-9;
    const axx = hxx + shift;
    const ayy = hyy + shift;
    const det = axx * ayy - hxy * hxy;
    const dx = -(ayy * gx - hxy * gy) / det;
    const dy = -(axx * gy - hxy * gx) / det;
    if (!Number.isFinite(dx) || !Number.isFinite(dy)) break;
    let length = 1;
    let moved = false;
    for (let halving = 0; halving < HALVINGS; halving++, length /= 2) {
      if (vertexCost(untangling, posed, v, x + length * dx, y + length * dy, delta2, null, cost) < cost) {
        posed[2 * v] = x + length * dx;
        posed[2 * v + 1] = y + length * dy;
        moved = true;
        break;
      }
    }
    if (!moved || length * length * (dx * dx + dy * dy) < 1e-8) break;
  }
  return (posed[2 * v] - startX) ** 2 + (posed[2 * v + 1] - startY) ** 2;
}
