import { HoneError } from '../errors.ts';
import { vertexCorners, type VertexCorners } from '../math/vertexCorners.ts';
import { smoothOutFolds } from './smoothOutFolds.ts';

/** What {@link untangleTriangles} needs of a mesh, computed once (`precomputeUntangling`). */
export interface Untangling {
  /** Vertex ids, 3 per triangle. */
  readonly triangles: Uint32Array;
  /** Per vertex, its triangle corners (`vertexCorners`). */
  readonly corners: VertexCorners;
  /** Per vertex, 1 when untangling may move it. */
  readonly movable: Uint8Array;
  /** Per triangle, the sign (±1) of its rest doubled signed area: a posed triangle is folded when its area has the other sign, or is 0. */
  readonly orientation: Float64Array;
  /** Per triangle, the least doubled area (in its rest orientation, pixels²) a moved vertex leaves it: `minimumShare` of its rest area. */
  readonly floor: Float64Array;
  /** Scratch: the vertices to move in a sweep. */
  readonly queue: Int32Array;
  /** Scratch: per vertex, the sweep that queued it last (-1 between calls). */
  readonly queuedIn: Int32Array;
  /** Scratch for moving one vertex: its constraint rows (see `Rows`), sized for the vertex with most triangles. */
  readonly rows: Rows;
  /** What `smoothOutFolds` needs of the rest shape, and its scratch. */
  readonly smoothing: FoldSmoothing;
}

/** What `smoothOutFolds` needs of the rest shape, and its scratch (part of an {@link Untangling}). */
export interface FoldSmoothing {
  /**
   * Per corner `3·t + i` (vertex v = triangles[3·t + i], then a and b round the triangle), R⁻¹ for its rest edges
   * R = [a − v, b − v] (columns), 4 numbers [p, q, r, s] = [[p, q], [r, s]], 1/pixels (not finite for a degenerate triangle).
   */
  readonly cornerInverse: Float64Array;
  /** Per triangle, its doubled signed rest area, pixels² (never 0: a degenerate one gets its orientation's sign times the least positive number). */
  readonly restArea: Float64Array;
  /** Scratch: per vertex, 1 while the region is being spread (0 between calls). */
  readonly reached: Uint8Array;
  /** Scratch: the vertices reached while spreading, one per vertex at most. */
  readonly spread: Int32Array;
  /** Scratch: the region's movable vertices. */
  readonly region: Int32Array;
  /** Scratch: per vertex, the last sweep of a try in which it moved (`smoothOutFolds`), -1 outside a try. */
  readonly movedIn: Int32Array;
  /** Scratch: the region's positions before a try, 2 per region vertex. */
  readonly saved: Float64Array;
  /** Scratch: one vertex's cost gradient and Hessian, [gx, gy, hxx, hxy, hyy]. */
  readonly derivatives: Float64Array;
  /** Scratch: the posed vertices as `untangleTriangles` got them, 2 per vertex. */
  readonly input: Float64Array;
  /** Scratch: the local moves' result, kept while `smoothOutFolds` tries from the input, 2 per vertex. */
  readonly best: Float64Array;
}

/**
 * One vertex's constraints while it is moved: per incident triangle k, its doubled area at v = (x, y) is
 * `gx[k]·x + gy[k]·y − gh[k]` and its floor `gf[k]`; then 4 box rows for the max-min programme; `chosen` is the
 * point picked.
 */
interface Rows {
  readonly gx: Float64Array;
  readonly gy: Float64Array;
  readonly gh: Float64Array;
  readonly gf: Float64Array;
  readonly chosen: Float64Array;
}

/**
 * Precomputes {@link untangleTriangles} for a mesh and the vertices it may move.
 * @param triangles Vertex ids, 3 per triangle.
 * @param rest Rest vertices `[x0, y0, ...]`, image pixels: each triangle's orientation and area are taken here.
 * @param movable Per vertex, 1 when untangling may move it (a jointed skin's bands), 0 when it must stay.
 * @param minimumShare The share of its rest area (strictly between 0 and 1) a triangle keeps when one of its vertices is moved. Default 0.05.
 * @returns The mesh's incidence, orientations, area floors and scratch.
 * @throws HoneError `BAD_ARGUMENT` when `movable` does not hold one flag per vertex, a triangle names a missing vertex, or `minimumShare` is not strictly between 0 and 1.
 * @example const untangling = precomputeUntangling(mesh.triangles, mesh.vertices, bands)
 */
export function precomputeUntangling(triangles: Uint32Array, rest: Float64Array, movable: Uint8Array, minimumShare = 0.05): Untangling {
  const vertexCount = rest.length >> 1;
  if (movable.length !== vertexCount) throw new HoneError('BAD_ARGUMENT', `movable holds ${movable.length} flags for ${vertexCount} vertices`);
  if (!(minimumShare > 0 && minimumShare < 1)) throw new HoneError('BAD_ARGUMENT', `minimumShare must lie strictly between 0 and 1, got ${minimumShare}`);
  for (let e = 0; e < triangles.length; e++) if (triangles[e] >= vertexCount) throw new HoneError('BAD_ARGUMENT', `triangle ${Math.floor(e / 3)} names vertex ${triangles[e]}, the mesh has ${vertexCount}`);
  const orientation = new Float64Array(triangles.length / 3);
  const floor = new Float64Array(triangles.length / 3);
  const restArea = new Float64Array(triangles.length / 3);
  for (let t = 0; t < orientation.length; t++) {
    const area = doubledArea(rest, triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
    orientation[t] = area < 0 ? -1 : 1;
    floor[t] = minimumShare * Math.abs(area);
    restArea[t] = area === 0 ? Number.MIN_VALUE : area;
  }
  const corners = vertexCorners(triangles, vertexCount);
  let most = 0;
  for (let v = 0; v < vertexCount; v++) most = Math.max(most, corners.starts[v + 1] - corners.starts[v]);
  const size = most + 4;
  const rows = { gx: new Float64Array(size), gy: new Float64Array(size), gh: new Float64Array(size), gf: new Float64Array(size), chosen: new Float64Array(2) };
  const smoothing = {
    cornerInverse: cornerInverses(triangles, rest),
    restArea,
    reached: new Uint8Array(vertexCount),
    spread: new Int32Array(vertexCount),
    region: new Int32Array(vertexCount),
    movedIn: new Int32Array(vertexCount).fill(-1),
    saved: new Float64Array(2 * vertexCount),
    derivatives: new Float64Array(5),
    input: new Float64Array(2 * vertexCount),
    best: new Float64Array(2 * vertexCount),
  };
  return { triangles, corners, movable, orientation, floor, queue: new Int32Array(vertexCount), queuedIn: new Int32Array(vertexCount).fill(-1), rows, smoothing };
}

/** `FoldSmoothing.cornerInverse` of a mesh. */
function cornerInverses(triangles: Uint32Array, rest: Float64Array): Float64Array {
  const inverse = new Float64Array(4 * triangles.length);
  for (let corner = 0; corner < triangles.length; corner++) {
    const base = corner - (corner % 3);
    const v = triangles[corner];
    const a = triangles[base + ((corner - base + 1) % 3)];
    const b = triangles[base + ((corner - base + 2) % 3)];
    const r11 = rest[2 * a] - rest[2 * v];
    const r21 = rest[2 * a + 1] - rest[2 * v + 1];
    const r12 = rest[2 * b] - rest[2 * v];
    const r22 = rest[2 * b + 1] - rest[2 * v + 1];
    // A degenerate triangle divides by 0: NaN or infinite entries, which make its cost infinite (never chosen).
    const det = r11 * r22 - r12 * r21;
    inverse[4 * corner] = r22 / det;
    inverse[4 * corner + 1] = -r12 / det;
    inverse[4 * corner + 2] = -r21 / det;
    inverse[4 * corner + 3] = r11 / det;
  }
  return inverse;
}

/**
 * Unfolds the folded triangles of a posed mesh in place, moving only movable vertices, in sweeps over the vertices
 * of folded triangles until none folds or a sweep moves nothing. Each such vertex goes to the point nearest it
 * where every triangle around it keeps at least its floor area (the nearest point of an intersection of
 * half-planes, one per incident triangle). Where there is none (the ring around it is itself tangled), it goes to
 * the point within one ring edge that folds the fewest of its triangles, the least area relative to its floor
 * breaking ties (the max-min untangling of Freitag & Plassmann), and only when that folds fewer than where it
 * was. So every move leaves fewer folded triangles around the vertex, or none and every floor kept. Where folds
 * are left (a tangled patch, not one vertex's ring), `smoothOutFolds` relaxes the movable vertices round them
 * together, from the posed vertices as they came in, then the local moves run again; whichever of the two results
 * leaves fewer folds is kept, so the count of folded triangles never grows. Why by hand: ARAP (`solveArap`) does
 * not guarantee against folds, and no npm package untangles a 2D mesh. A frame without folds costs one pass over
 * the triangles' areas.
 * @param untangling From `precomputeUntangling` (its scratch is overwritten).
 * @param posed Posed vertices `[x0, y0, ...]`, image pixels, changed in place.
 * @param held Optional, per vertex: 1 where a movable vertex must stay this time (a jointed skin's band vertices settled onto their parts).
 * @param maxSweeps Most sweeps of the local moves. Default 8.
 * @returns How many triangles are still folded (their movable vertices could not unfold them).
 * @example untangleTriangles(skin.untangling, posed)
 */
export function untangleTriangles(untangling: Untangling, posed: Float64Array, held?: Uint8Array, maxSweeps = 8): number {
  const local = moveFoldedVertices(untangling, posed, held, maxSweeps);
  if (local === 0) return local;
  // The local moves can leave a patch more tangled for smoothOutFolds than ARAP left it: try it on what came in
  // (then the local moves again), and keep whichever leaves fewer folds.
  const { input, best } = untangling.smoothing;
  best.set(posed);
  posed.set(input);
  const smoothed = smoothOutFolds(untangling, posed, held);
  const left = smoothed === 0 ? 0 : moveFoldedVertices(untangling, posed, held, maxSweeps);
  if (left <= local) return left;
  posed.set(best);
  return local;
}

/** The local moves of `untangleTriangles` (saving what came in to `smoothing.input` when anything is folded); returns the folds left. */
function moveFoldedVertices(untangling: Untangling, posed: Float64Array, held: Uint8Array | undefined, maxSweeps: number): number {
  const { triangles, orientation, movable, queue, queuedIn } = untangling;
  let folded = 0;
  let touched = false;
  for (let sweep = 0; ; sweep++) {
    let queued = 0;
    folded = 0;
    for (let t = 0; t < orientation.length; t++) {
      if (orientation[t] * doubledArea(posed, triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]) > 0) continue;
      folded++;
      for (let i = 0; i < 3; i++) {
        const v = triangles[3 * t + i];
        if (movable[v] && !held?.[v] && queuedIn[v] !== sweep) {
          queuedIn[v] = sweep;
          queue[queued++] = v;
        }
      }
    }
    if (sweep === 0 && folded > 0) untangling.smoothing.input.set(posed);
    touched ||= queued > 0;
    if (folded === 0 || queued === 0 || sweep === maxSweeps) break;
    let moved = 0;
    for (let q = 0; q < queued; q++) if (relocate(untangling, posed, queue[q])) moved++;
    if (moved === 0) break;
  }
  if (touched) queuedIn.fill(-1);
  return folded;
}

/** Twice the signed area of triangle (a, b, c) in `p`. */
function doubledArea(p: Float64Array, a: number, b: number, c: number): number {
  return (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1]) - (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]);
}

/**
 * Moves v to the nearest point where each triangle around it keeps its floor area, or, when there is none (the
 * ring around v is itself tangled), to `fairestPoint`. Returns whether it moved.
 */
function relocate(untangling: Untangling, posed: Float64Array, v: number): boolean {
  const { triangles, corners, orientation, floor, rows } = untangling;
  const { gx, gy, gh, gf, chosen } = rows;
  const first = corners.starts[v];
  const count = corners.starts[v + 1] - first;
  const px = posed[2 * v];
  const py = posed[2 * v + 1];
  let radius = 0;
  for (let k = 0; k < count; k++) {
    const corner = corners.corners[first + k];
    const base = corner - (corner % 3);
    const a = triangles[base + ((corner - base + 1) % 3)];
    const b = triangles[base + ((corner - base + 2) % 3)];
    const ax = posed[2 * a];
    const ay = posed[2 * a + 1];
    const bx = posed[2 * b];
    const by = posed[2 * b + 1];
    // doubledArea(v, a, b) = (ax·by − ay·bx) + x·(ay − by) + y·(bx − ax): linear in v = (x, y).
    const s = orientation[base / 3];
    gx[k] = s * (ay - by);
    gy[k] = s * (bx - ax);
    gh[k] = -s * (ax * by - ay * bx);
    gf[k] = floor[base / 3];
    radius = Math.max(radius, Math.abs(ax - px), Math.abs(ay - py), Math.abs(bx - px), Math.abs(by - py));
  }
  if (!nearestFeasible(rows, count, px, py) && !fairestPoint(rows, count, px, py, radius)) return false;
  if (chosen[0] === px && chosen[1] === py) return false;
  posed[2 * v] = chosen[0];
  posed[2 * v + 1] = chosen[1];
  return true;
}

/** Whether (x, y) gives every incident triangle its floor area (up to rounding). */
function meetsFloors({ gx, gy, gh, gf }: Rows, count: number, x: number, y: number): boolean {
  for (let k = 0; k < count; k++) if (gx[k] * x + gy[k] * y - gh[k] < gf[k] * (1 - 1e-9)) return false;
  return true;
}

/**
 * Writes into `rows.chosen` the point nearest (px, py) where every incident triangle keeps its floor area (the
 * vertex's kernel shrunk by the floors: an intersection of half-planes), and returns whether there is one. The
 * nearest point of a convex region to a point outside it lies on an edge (a projection onto one line) or at a
 * corner (two lines' crossing), so those are the candidates.
 */
function nearestFeasible(rows: Rows, count: number, px: number, py: number): boolean {
  const { gx, gy, gh, gf, chosen } = rows;
  if (meetsFloors(rows, count, px, py)) {
    chosen[0] = px;
    chosen[1] = py;
    return true;
  }
  let bestDistance = Infinity;
  for (let i = 0; i < count; i++) {
    const length2 = gx[i] * gx[i] + gy[i] * gy[i];
    const gap = gh[i] + gf[i] - (gx[i] * px + gy[i] * py);
    if (length2 === 0 || gap <= 0) continue;
    const x = px + (gap / length2) * gx[i];
    const y = py + (gap / length2) * gy[i];
    const d = (x - px) ** 2 + (y - py) ** 2;
    if (d < bestDistance && meetsFloors(rows, count, x, y)) {
      bestDistance = d;
      chosen[0] = x;
      chosen[1] = y;
    }
  }
  for (let i = 0; i < count; i++) {
    for (let j = i + 1; j < count; j++) {
      const det = gx[i] * gy[j] - gy[i] * gx[j];
      if (Math.abs(det) <= 1e-12 * (gx[i] * gx[i] + gy[i] * gy[i] + gx[j] * gx[j] + gy[j] * gy[j])) continue;
      const hi = gh[i] + gf[i];
      const hj = gh[j] + gf[j];
      const x = (hi * gy[j] - gy[i] * hj) / det;
      const y = (gx[i] * hj - hi * gx[j]) / det;
      const d = (x - px) ** 2 + (y - py) ** 2;
      if (d < bestDistance && meetsFloors(rows, count, x, y)) {
        bestDistance = d;
        chosen[0] = x;
        chosen[1] = y;
      }
    }
  }
  return bestDistance < Infinity;
}

/** How many incident triangles (x, y) leaves folded, and the least of their areas relative to their floors. */
function foldsAt({ gx, gy, gh, gf }: Rows, count: number, x: number, y: number): { folded: number; least: number } {
  let folded = 0;
  let least = Infinity;
  for (let k = 0; k < count; k++) {
    const area = gx[k] * x + gy[k] * y - gh[k];
    if (area <= 0) folded++;
    least = Math.min(least, area / Math.max(gf[k], 1e-12));
  }
  return { folded, least };
}

/**
 * Where the shrunk kernel is empty: writes into `rows.chosen` the point within `radius` (a box) of v that folds the
 * fewest of its triangles and, among those, maximises the least of their areas relative to their floors (the
 * max-min untangling of Freitag & Plassmann); returns false when it folds no fewer than v's own position. A
 * linear programme in (x, y, s), solved by trying every corner of its constraints (three made equalities):
 * a vertex has a handful of triangles, so that is a few hundred 3×3 solves.
 */
function fairestPoint(rows: Rows, count: number, px: number, py: number, radius: number): boolean {
  const { gx, gy, gh, gf, chosen } = rows;
  if (radius === 0) return false;
  // Rows a·x + b·y − c·s ≥ d: each triangle's area ≥ s·floor, then the box |x − px|, |y − py| ≤ radius (c = 0).
  const total = count + 4;
  for (let k = 0; k < count; k++) gf[k] = Math.max(gf[k], 1e-12);
  gx.set([1, -1, 0, 0], count);
  gy.set([0, 0, 1, -1], count);
  gf.set([0, 0, 0, 0], count);
  gh.set([px - radius, -px - radius, py - radius, -py - radius], count);
  const now = foldsAt(rows, count, px, py);
  let bestFolded = now.folded;
  let bestLeast = -Infinity;
  const slack = radius * (1 + 1e-9);
  for (let i = 0; i < total; i++) {
    for (let j = i + 1; j < total; j++) {
      // Cofactors of the rows i and j, for Cramer's rule with any third row k.
      const xy = gx[i] * gy[j] - gy[i] * gx[j];
      const xs = gx[i] * gf[j] - gf[i] * gx[j];
      const ys = gy[i] * gf[j] - gf[i] * gy[j];
      const xh = gx[i] * gh[j] - gh[i] * gx[j];
      const yh = gy[i] * gh[j] - gh[i] * gy[j];
      const hs = gh[i] * gf[j] - gf[i] * gh[j];
      for (let k = j + 1; k < total; k++) {
        // Rows (a, b, −c | d) for unknowns (x, y, s); each determinant expanded along row k.
        const det = -gx[k] * ys + gy[k] * xs - gf[k] * xy;
        if (Math.abs(det) < 1e-12) continue;
        const x = (-gh[k] * ys + gy[k] * hs + gf[k] * yh) / det;
        const y = (-gx[k] * hs + gh[k] * xs - gf[k] * xh) / det;
        if (!(Math.abs(x - px) <= slack && Math.abs(y - py) <= slack)) continue;
        const { folded, least } = foldsAt(rows, count, x, y);
        if (folded < bestFolded || (folded === bestFolded && folded < now.folded && least > bestLeast)) {
          bestFolded = folded;
          bestLeast = least;
          chosen[0] = x;
          chosen[1] = y;
        }
      }
    }
  }
  return bestFolded < now.folded;
}
