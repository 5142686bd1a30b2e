import type { Contour } from '../types.ts';
import { HoneError } from '../errors.ts';
import { findEdgeConflicts } from '../polygon/findEdgeConflicts.ts';
import { clipCut } from './clipCut.ts';
import { distanceToRing } from './distanceToRing.ts';
import { slitSides } from './slitSides.ts';
import { segmentParameter } from '../math/segmentParameter.ts';

/** Options of {@link placeCuts}; every field has a default. */
export interface PlaceCutsOptions {
  /** Width of a slit in pixels: the gap between its two sides. Default 1. */
  readonly width?: number;
  /** Smallest distance in pixels between a slit and the outline, except where it is joined to it. Default 2. */
  readonly clearance?: number;
  /** A cut's end at most this far from the outline, in pixels, is joined to it. Default max(8, 2 × mean polygon edge). */
  readonly snap?: number;
  /** Spacing of a slit's points in pixels. Default the polygon's mean edge length (at least 2). */
  readonly spacing?: number;
}

/** What {@link placeCuts} made of the cuts. */
export interface PlacedCuts {
  /** The outer polygon with one thin notch per cut joined to the outline (the input itself when there is none). */
  readonly polygon: Contour;
  /** One thin hole per cut that floats inside the shape (neither end near the outline). */
  readonly holes: Contour[];
  /** The slits' centre lines, `[x0, y0, ...]` image pixels: the notches' first (joined end on the outline), then the holes'. */
  readonly cuts: Float64Array[];
  /** Per entry of `holes`, its centre line (the same array as in `cuts`). */
  readonly holeCuts: Float64Array[];
}

/**
 * Turns cut strokes into slits of the contour CDT, so that the part a cut outlines (an arm drawn over the
 * body) becomes a limb of its own: the skeleton branches where the slit ends, and the pick's flood, which
 * never crosses the outline, stops at it.
 *
 * A slit is a sliver of outside `width` pixels wide along the part of the cut that runs inside the shape
 * (`clipCut`: at least `clearance` from the outline). When one of its ends lies within `snap` of the outline
 * (the nearer end, never both, so a cut never cuts the shape in two) the sliver is a notch of the outer
 * polygon entered from there:
 *
 *     a ──── Q1 ┐ ┌ Q2 ──── b      outline edge a→b, notch mouth Q1 Q2 (width apart)
 *               │ │
 *               │ │  left / right sides along the cut
 *               └─┘  tip (the cut's far end, one point)
 *
 * so the CDT stays the paper's: one ring, a tree. A cut with both ends far from the outline is a thin hole
 * instead (a loop, cut for picking as holes are). A notch that would make the polygon non-simple (it crosses
 * another cut) is dropped, and so is a hole ring that is not simple; the triangulation drops holes it
 * cannot honour (`rigPiece`). Without cuts the polygon is returned as it is.
 * @param polygon The simplified outer polygon (`[x0, y0, ...]`, image pixels, origin top-left, y down).
 * @param cuts Cut polylines, each `[x0, y0, x1, y1, ...]` in image pixels.
 * @param options See {@link PlaceCutsOptions}.
 * @returns The notched polygon, the thin holes and the centre lines used.
 * @throws HoneError `BAD_COORDINATES` when a cut has a coordinate that is not finite, or an odd length.
 * @example placeCuts(rig.polygon, [Float64Array.of(0, 40, 60, 40)]).polygon.points.length // grows by the notch
 */
export function placeCuts(polygon: Contour, cuts: readonly Float64Array[], options: PlaceCutsOptions = {}): PlacedCuts {
  if (cuts.length === 0) return { polygon, holes: [], cuts: [], holeCuts: [] };
  checkCuts(cuts);
  const spacing = options.spacing ?? Math.max(2, meanEdge(polygon.points));
  const width = options.width ?? 1;
  const clearance = Math.max(options.clearance ?? 2, width);
  const snap = options.snap ?? Math.max(8, 2 * spacing);
  let points = polygon.points;
  const notched: Float64Array[] = [];
  const holes: Contour[] = [];
  const holeCuts: Float64Array[] = [];
  for (const cut of cuts) {
    for (const stretch of clipCut(cut, polygon.points, clearance, spacing, 2 * spacing)) {
      const first = distanceToRing(polygon.points, stretch[0], stretch[1]);
      const last = distanceToRing(polygon.points, stretch[stretch.length - 2], stretch[stretch.length - 1]);
      const slit = first <= last ? stretch : reversed(stretch);
      const notch = Math.min(first, last) <= snap ? notchPolygon(points, slit, width) : null;
      if (notch) {
        points = notch.points;
        notched.push(notch.line);
        continue;
      }
      const ring = holeRing(slit, width);
      if (ring) {
        holes.push({ points: ring });
        holeCuts.push(slit);
      }
    }
  }
  return { polygon: notched.length ? { points } : polygon, holes, cuts: [...notched, ...holeCuts], holeCuts };
}

function checkCuts(cuts: readonly Float64Array[]): void {
  cuts.forEach((cut, c) => {
    if (cut.length % 2 !== 0) throw new HoneError('BAD_COORDINATES', `cut ${c} has an odd number of coordinates`);
    for (let i = 0; i < cut.length; i++) {
      if (!Number.isFinite(cut[i])) throw new HoneError('BAD_COORDINATES', `cut ${c} point ${i >> 1} has a NaN or infinite coordinate`);
    }
  });
}

/**
 * Inserts a notch along `slit` (whose first point is the end near the outline) into the polygon at the edge
 * nearest that end; null when the edge is too short or the result is not simple.
 */
function notchPolygon(points: Float64Array, slit: Float64Array, width: number): { points: Float64Array; line: Float64Array } | null {
  const n = points.length >> 1;
  const sx = slit[0];
  const sy = slit[1];
  const { edge, s } = nearestEdge(points, sx, sy);
  const ax = points[2 * edge];
  const ay = points[2 * edge + 1];
  const b = (edge + 1) % n;
  const ex = points[2 * b] - ax;
  const ey = points[2 * b + 1] - ay;
  const length = Math.hypot(ex, ey);
  if (length < 3 * width) return null;
  const along = Math.min(length - 1.5 * width, Math.max(1.5 * width, s * length));
  const ux = ex / length;
  const uy = ey / length;
  const qx = ax + ux * along;
  const qy = ay + uy * along;
  // The centre line runs from the mouth Q into the shape; its sides start at Q1 (toward a) and Q2 (toward b).
  const line = new Float64Array(slit.length + 2);
  line.set([qx, qy], 0);
  line.set(slit, 2);
  const { left, right } = slitSides(line, width);
  const k = line.length >> 1;
  const dx = line[2] - qx;
  const dy = line[3] - qy;
  const towardAOnLeft = dx * -uy - dy * -ux > 0;
  const [first, second] = towardAOnLeft ? [left, right] : [right, left];
  const inserted: number[] = [qx - (ux * width) / 2, qy - (uy * width) / 2];
  for (let i = 1; i < k - 1; i++) inserted.push(first[2 * i], first[2 * i + 1]);
  inserted.push(line[2 * k - 2], line[2 * k - 1]);
  for (let i = k - 2; i >= 1; i--) inserted.push(second[2 * i], second[2 * i + 1]);
  inserted.push(qx + (ux * width) / 2, qy + (uy * width) / 2);
  const out = new Float64Array(points.length + inserted.length);
  out.set(points.subarray(0, 2 * edge + 2), 0);
  out.set(inserted, 2 * edge + 2);
  out.set(points.subarray(2 * edge + 2), 2 * edge + 2 + inserted.length);
  if (findEdgeConflicts(out, 1e-3).length > 0) return null;
  return { points: out, line };
}

/** The thin hole along a floating slit: one end point, the left side, the other end point, the right side back. */
function holeRing(slit: Float64Array, width: number): Float64Array | null {
  const k = slit.length >> 1;
  if (k < 2) return null;
  const { left, right } = slitSides(slit, width);
  const ring: number[] = [slit[0], slit[1]];
  for (let i = 1; i < k - 1; i++) ring.push(left[2 * i], left[2 * i + 1]);
  ring.push(slit[2 * k - 2], slit[2 * k - 1]);
  for (let i = k - 2; i >= 1; i--) ring.push(right[2 * i], right[2 * i + 1]);
  if (ring.length < 6) {
    // A two-point slit: a thin quadrilateral instead of a degenerate two-point ring.
    const mx = (slit[0] + slit[2]) / 2;
    const my = (slit[1] + slit[3]) / 2;
    const dx = slit[2] - slit[0];
    const dy = slit[3] - slit[1];
    const l = Math.hypot(dx, dy) || 1;
    ring.splice(2, 0, mx - (dy / l) * (width / 2), my + (dx / l) * (width / 2));
    ring.push(mx + (dy / l) * (width / 2), my - (dx / l) * (width / 2));
  }
  const out = Float64Array.from(ring);
  return findEdgeConflicts(out, 1e-3).length > 0 ? null : out;
}

/** The polygon edge nearest (x, y) and the parameter s ∈ [0, 1] of the nearest point on it. */
function nearestEdge(points: Float64Array, x: number, y: number): { edge: number; s: number } {
  const n = points.length >> 1;
  let edge = 0;
  let bestS = 0;
  let best = Infinity;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const ax = points[2 * i];
    const ay = points[2 * i + 1];
    const ex = points[2 * j] - ax;
    const ey = points[2 * j + 1] - ay;
    const s = segmentParameter(x, y, ax, ay, ex, ey);
    const d = Math.hypot(x - ax - s * ex, y - ay - s * ey);
    if (d < best) {
      best = d;
      edge = i;
      bestS = s;
    }
  }
  return { edge, s: bestS };
}

function reversed(points: Float64Array): Float64Array {
  const out = new Float64Array(points.length);
  for (let i = 0; i < points.length; i += 2) {
    out[points.length - 2 - i] = points[i];
    out[points.length - 1 - i] = points[i + 1];
  }
  return out;
}

function meanEdge(points: Float64Array): number {
  const n = points.length >> 1;
  let sum = 0;
  for (let i = 0, j = n - 1; i < n; j = i++) sum += Math.hypot(points[2 * i] - points[2 * j], points[2 * i + 1] - points[2 * j + 1]);
  return n > 0 ? sum / n : 0;
}
