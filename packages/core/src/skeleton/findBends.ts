import type { ChordalAxis } from '../types.ts';

/** The thresholds of bend detection (see `SkeletonOptions`). */
export interface BendSettings {
  /** Smallest turn, in degrees, between the two halves of a bone for a bend joint. */
  readonly bendAngle: number;
  /** Smallest deviation of the bend point from the bone's chord, in local widths. */
  readonly bendDeviation: number;
  /** Smallest distance along the axis from a bend to either joint of its bone, in local widths. */
  readonly bendSeparation: number;
  /** Most bend joints on one bone. */
  readonly maxBendsPerBone: number;
}

/**
 * Where a bone's axis path bends strongly enough for an extra joint (an elbow, a knee): indices into `path`,
 * ascending, of the path points to split at.
 *
 * Douglas–Peucker-like: the path is smoothed over about one local width (each point replaced by the mean of
 * the path points within half a local width of it along the path), the point farthest from the chord between
 * the bone's two joints is the candidate, and it is accepted when it lies at least `bendDeviation` local widths
 * off the chord, the smoothed path turns there by at least `bendAngle` (the angle between the directions to the
 * two joints, subtracted from 180°), and it is at least `bendSeparation` local widths along the path from both
 * joints. The best split of all pieces is taken first, up to `maxBendsPerBone`.
 *
 * @param axis The chordal axis (`vertexWidths` gives the local width in pixels).
 * @param path Axis vertex ids of the bone from one joint to the other.
 * @param settings Thresholds.
 * @example findBends(axis, [0, 1, 2, 3, 4, 5, 6], settings) // [3]
 */
export function findBends(axis: ChordalAxis, path: readonly number[], settings: BendSettings): number[] {
  const count = path.length;
  if (count < 3 || settings.maxBendsPerBone <= 0) return [];
  const { arc, sx, sy } = smoothPath(axis, path);
  const splits: number[] = [];
  const cosLimit = Math.cos((settings.bendAngle * Math.PI) / 180);
  while (splits.length < settings.maxBendsPerBone) {
    const joints = [0, ...splits, count - 1];
    let best = -1;
    let bestScore = 0;
    for (let j = 0; j + 1 < joints.length; j++) {
      const candidate = bestSplit(axis, path, arc, sx, sy, joints[j], joints[j + 1], settings, cosLimit);
      if (candidate.index >= 0 && candidate.score > bestScore) {
        best = candidate.index;
        bestScore = candidate.score;
      }
    }
    if (best < 0) break;
    splits.push(best);
    splits.sort((a, b) => a - b);
  }
  return splits;
}

/** The accepted split point of path[lo..hi] with the largest deviation in local widths, or index -1. */
function bestSplit(
  axis: ChordalAxis,
  path: readonly number[],
  arc: Float64Array,
  sx: Float64Array,
  sy: Float64Array,
  lo: number,
  hi: number,
  settings: BendSettings,
  cosLimit: number,
): { index: number; score: number } {
  const ax = sx[lo];
  const ay = sy[lo];
  const cx = sx[hi] - ax;
  const cy = sy[hi] - ay;
  const chord = len(cx, cy);
  let index = -1;
  let score = 0;
  for (let i = lo + 1; i < hi; i++) {
    const width = Math.max(axis.vertexWidths[path[i]], 1e-9);
    const separation = settings.bendSeparation * width;
    if (arc[i] - arc[lo] < separation || arc[hi] - arc[i] < separation) continue;
    const deviation = chord > 0 ? Math.abs(cx * (sy[i] - ay) - cy * (sx[i] - ax)) / chord : len(sx[i] - ax, sy[i] - ay);
    const relative = deviation / width;
    if (relative < settings.bendDeviation || relative <= score) continue;
    // The turn at i is 180° minus the angle between the directions to the two joints: test its cosine.
    const ux = ax - sx[i];
    const uy = ay - sy[i];
    const vx = sx[hi] - sx[i];
    const vy = sy[hi] - sy[i];
    const norms = len(ux, uy) * len(vx, vy);
    if (norms === 0 || -(ux * vx + uy * vy) / norms > cosLimit) continue;
    index = i;
    score = relative;
  }
  return { index, score };
}

/** Arc length along the path and the path smoothed over half a local width each way (ends kept in place). */
function smoothPath(axis: ChordalAxis, path: readonly number[]) {
  const count = path.length;
  const p = axis.vertices;
  const arc = new Float64Array(count);
  for (let i = 1; i < count; i++) {
    arc[i] = arc[i - 1] + len(p[2 * path[i]] - p[2 * path[i - 1]], p[2 * path[i] + 1] - p[2 * path[i - 1] + 1]);
  }
  // Prefix sums make each window's mean O(1); its bounds are found by binary search on the arc length.
  const cx = new Float64Array(count + 1);
  const cy = new Float64Array(count + 1);
  for (let i = 0; i < count; i++) {
    cx[i + 1] = cx[i] + p[2 * path[i]];
    cy[i + 1] = cy[i] + p[2 * path[i] + 1];
  }
  const sx = new Float64Array(count);
  const sy = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    // A symmetric window keeps a straight run straight; it shrinks near the ends so the joints stay fixed.
    const reach = Math.min(axis.vertexWidths[path[i]] / 2, arc[i], arc[count - 1] - arc[i]);
    const lo = firstAtLeast(arc, arc[i] - reach, 0, i);
    const hi = firstAtLeast(arc, arc[i] + reach + 1e-12, i + 1, count);
    sx[i] = (cx[hi] - cx[lo]) / (hi - lo);
    sy[i] = (cy[hi] - cy[lo]) / (hi - lo);
  }
  return { arc, sx, sy };
}

/** The first index in [from, to) whose arc length is >= value, or `to`. */
function firstAtLeast(arc: Float64Array, value: number, from: number, to: number): number {
  let lo = from;
  let hi = to;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (arc[mid] < value) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** Length of (x, y); cheaper than Math.hypot in hot loops. */
function len(x: number, y: number): number {
  return Math.sqrt(x * x + y * y);
}
