import type { Contour } from '../types.ts';
import { HoneError } from '../errors.ts';
import { orient2d } from 'robust-predicates';
import { signedArea } from '../math/polygonArea.ts';
import { traceContours } from '../contour/traceContours.ts';
import { douglasPeuckerClosed } from '../polygon/douglasPeuckerClosed.ts';
import { findEdgeConflicts } from '../polygon/findEdgeConflicts.ts';
import { refineUntilSimple } from '../polygon/refineUntilSimple.ts';
import { resampleEvenly } from '../polygon/resampleEvenly.ts';
import { separateRepeatedPoints } from '../polygon/separateRepeatedPoints.ts';
import { fillStrokeLoops } from './fillStrokeLoops.ts';
import { pointsBounds } from '../math/pointsBounds.ts';

/** Options of `strokeToContour`. */
export interface StrokeOptions {
  /** Edge length of the resampled contour in canvas pixels. Default: perimeter / 256, clamped to [0.5, 4]. */
  readonly spacing?: number;
}

/**
 * Turns a closed freehand stroke into a contour: validated, closed, evenly resampled, simple.
 *
 * - Closing: the last point is always joined to the first by a straight segment, however far apart
 *   they are (a repeated closing point is dropped).
 * - Resampling: points at equal arc length `spacing` apart (the closing segment included).
 * - Self-crossing strokes are **repaired** to the outer boundary of the union of the loops they make:
 *   the stroke is rasterized on a grid of cell `max(size / 512, spacing / 8)` px, every loop filled,
 *   and the filled piece's outer boundary traced (`traceContours`), so the repaired outline is
 *   accurate to about half a cell (it lies up to half a cell outside the stroke). A stroke that merely
 *   touches or retraces itself is repaired the same way. A loop drawn inside another one disappears
 *   (it is not a hole); loops meeting at a single point are joined by a thin neck.
 * - Orientation: the result has a positive `signedArea` (clockwise as seen on screen, y down), like a
 *   traced outer contour, whichever way the stroke was drawn.
 * @param points `[x0, y0, x1, y1, ...]` in drawing order, canvas pixels (origin top-left, y down).
 * @param options `{ spacing }`.
 * @returns The closed contour, `[x0, y0, ...]` in canvas pixels, simple, at least 3 points.
 * @throws HoneError `BAD_COORDINATES` for NaN or infinite coordinates or an odd number of values;
 *   `TOO_FEW_POINTS` for fewer than 3 distinct points or a stroke with no area (all points on one line);
 *   `BAD_ARGUMENT` for a spacing that is not a positive number.
 * @example strokeToContour(new Float64Array([0, 0, 100, 0, 50, 80])).points
 */
export function strokeToContour(points: Float64Array, options: StrokeOptions = {}): Contour {
  const pts = distinctConsecutive(validate(points));
  const n = pts.length >> 1;
  if (n < 3 || countDistinct(pts) < 3) {
    throw new HoneError('TOO_FEW_POINTS', `the stroke has ${Math.min(n, countDistinct(pts))} distinct point(s); it needs at least 3`);
  }
  if (allCollinear(pts)) throw new HoneError('TOO_FEW_POINTS', 'the stroke encloses no area: all its points lie on one line');
  const perimeter = closedLength(pts);
  const spacing = options.spacing ?? Math.min(Math.max(perimeter / 256, 0.5), 4);
  if (!(spacing > 0 && Number.isFinite(spacing))) throw new HoneError('BAD_ARGUMENT', `spacing must be a positive number, got ${spacing}`);
  let out: Float64Array;
  if (findEdgeConflicts(pts, 0).length === 0) {
    out = resampleSimple(pts, Uint32Array.from({ length: n }, (_, i) => i), spacing);
  } else {
    out = outerBoundaryOfLoops(pts, spacing);
  }
  if (signedArea(out) < 0) out = reverse(out);
  return { points: out };
}

function validate(points: Float64Array): Float64Array {
  if (points.length % 2 !== 0) throw new HoneError('BAD_COORDINATES', `the stroke has an odd number of coordinates (${points.length})`);
  for (let i = 0; i < points.length; i++) {
    if (!Number.isFinite(points[i])) {
      throw new HoneError('BAD_COORDINATES', `stroke point ${i >> 1} has a ${Number.isNaN(points[i]) ? 'NaN' : 'infinite'} coordinate`);
    }
  }
  return points;
}

/** Drops points equal to their predecessor, and a last point equal to the first. */
function distinctConsecutive(points: Float64Array): Float64Array {
  const out: number[] = [];
  for (let i = 0; i < points.length; i += 2) {
    const k = out.length;
    if (k >= 2 && out[k - 2] === points[i] && out[k - 1] === points[i + 1]) continue;
    out.push(points[i], points[i + 1]);
  }
  while (out.length >= 4 && out[0] === out[out.length - 2] && out[1] === out[out.length - 1]) out.length -= 2;
  return Float64Array.from(out);
}

function countDistinct(points: Float64Array): number {
  const seen = new Set<string>();
  for (let i = 0; i < points.length && seen.size < 3; i += 2) seen.add(`${points[i]},${points[i + 1]}`);
  return seen.size;
}

function allCollinear(points: Float64Array): boolean {
  const ax = points[0], ay = points[1];
  let b = 2;
  while (b < points.length && points[b] === ax && points[b + 1] === ay) b += 2;
  for (let i = b + 2; i < points.length; i += 2) {
    if (orient2d(ax, ay, points[b], points[b + 1], points[i], points[i + 1]) !== 0) return false;
  }
  return true;
}

function closedLength(points: Float64Array): number {
  const n = points.length >> 1;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    sum += Math.hypot(points[2 * j] - points[2 * i], points[2 * j + 1] - points[2 * i + 1]);
  }
  return sum;
}

/** Even resampling of a simple outline through its `kept` points, made simple again where it folds. */
function resampleSimple(source: Float64Array, kept: Uint32Array, spacing: number): Float64Array {
  return refineUntilSimple(source, resampleEvenly(source, kept, spacing));
}

/** The outer boundary of the union of the stroke's loops, traced on a fine raster, then resampled. */
function outerBoundaryOfLoops(points: Float64Array, spacing: number): Float64Array {
  const [minX, minY, maxX, maxY] = pointsBounds(points);
  const size = Math.max(maxX - minX, maxY - minY);
  const raster = fillStrokeLoops(points, Math.max(size / 512, spacing / 8));
  const traced = traceContours(raster.mask).outer.points;
  const scaled = new Float64Array(traced.length);
  for (let i = 0; i < traced.length; i += 2) {
    scaled[i] = raster.originX + traced[i] * raster.cell;
    scaled[i + 1] = raster.originY + traced[i + 1] * raster.cell;
  }
  const source = separateRepeatedPoints(scaled);
  let kept = douglasPeuckerClosed(source, 0.75 * raster.cell);
  if (kept.length < 3) kept = Uint32Array.from({ length: source.length >> 1 }, (_, i) => i);
  return resampleSimple(source, kept, spacing);
}

function reverse(points: Float64Array): Float64Array {
  const n = points.length >> 1;
  const out = new Float64Array(points.length);
  for (let i = 0; i < n; i++) {
    out[2 * i] = points[2 * (n - 1 - i)];
    out[2 * i + 1] = points[2 * (n - 1 - i) + 1];
  }
  return out;
}
