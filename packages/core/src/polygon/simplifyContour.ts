import type { Contour } from '../types.ts';
import { HoneError } from '../errors.ts';
import { signedArea } from '../math/polygonArea.ts';
import { douglasPeuckerClosed } from './douglasPeuckerClosed.ts';
import { findEdgeConflicts } from './findEdgeConflicts.ts';
import { refineUntilSimple } from './refineUntilSimple.ts';
import { resampleEvenly } from './resampleEvenly.ts';
import { separateRepeatedPoints } from './separateRepeatedPoints.ts';

/** Options of `simplifyContour`. */
export interface SimplifyOptions {
  /** Level of detail in [0, 1]: 0 = coarse (long edges), 1 = fine (short edges). Default 0.5. */
  readonly detail?: number;
}

/**
 * Turns a traced contour into the polygon the CDT works on: smoothed, evenly resampled as Teddy does
 * (edges of nearly equal length), simple, without duplicate points or points on other edges.
 *
 * Steps, all driven by `detail` = d in [0, 1]:
 * 1. Zero-width parts (a 1-pixel neck or spur, whose points the tracer passes twice) are opened by a
 *    fifth of a pixel (`separateRepeatedPoints`), so the outline is a simple polygon.
 * 2. Pixel staircase noise is removed by Douglas–Peucker with tolerance `1 − d / 2` pixels (0.75 at d = 0.5).
 * 3. The result is resampled at equal arc length with edge length
 *    `L = clamp(s · min(√A / 28, w / 3), 1, 8 · s)`, where `s = 2^(1 − 2d)` (2, 1, ½ at d = 0, ½, 1),
 *    A is the enclosed area and `w = 2A / perimeter` the shape's mean width (a stick figure's limb
 *    width): edges follow the size of the shape but stay well below the width of its limbs, so the
 *    chordal axis still sees thin limbs.
 * 4. Wherever the resampled polygon is not simple (crossing or touching edges, a point on another edge
 *    or closer than 1e-6 px to it, a zero-length edge), the source points its conflicting edges replaced
 *    are given back until it is (`refineUntilSimple`).
 * 5. Coordinates are rounded to 1/64 px (before the check of step 4), so that no run of resampled points
 *    is collinear only up to rounding noise: delaunator's floating-point in-circle test and Constrainautor
 *    fail on such near-degenerate runs.
 * Orientation (the sign of `signedArea`) is preserved: outer contours stay positive, holes negative.
 * @param contour The traced outline, `[x0, y0, ...]` in image pixels (e.g. `traceContours(mask).outer`).
 * @param options `{ detail }`, default 0.5.
 * @returns A simple polygon with at least 3 points, same orientation, image pixels.
 * @throws HoneError `TOO_FEW_POINTS` when the outline has fewer than 3 points or encloses no area
 *   (a single pixel, a 1-pixel-wide line); `BAD_COORDINATES` for NaN or infinite coordinates;
 *   `BAD_ARGUMENT` for a detail outside [0, 1]; `SELF_CROSSING_STROKE` for an outline that crosses itself
 *   (never a traced one) and that step 4 cannot untangle.
 * @example const polygon = simplifyContour(traceContours(mask).outer, { detail: 0.5 });
 */
export function simplifyContour(contour: Contour, options: SimplifyOptions = {}): Contour {
  const detail = options.detail ?? 0.5;
  if (!(detail >= 0 && detail <= 1)) throw new HoneError('BAD_ARGUMENT', `detail must be in [0, 1], got ${detail}`);
  const input = contour.points;
  const n = input.length >> 1;
  if (n < 3) throw new HoneError('TOO_FEW_POINTS', `the contour has ${n} point(s); a polygon needs at least 3`);
  for (let i = 0; i < 2 * n; i++) {
    if (!Number.isFinite(input[i])) throw new HoneError('BAD_COORDINATES', `contour coordinate ${i} is ${input[i]}`);
  }
  const area = signedArea(input);
  if (Math.abs(area) <= 1e-9 * diagonal2(input)) {
    throw new HoneError('TOO_FEW_POINTS', 'the contour encloses no area (a single pixel or a line)');
  }
  const source = snapToGrid(separateRepeatedPoints(input));
  let kept = douglasPeuckerClosed(source, 1 - detail / 2);
  if (kept.length < 3) kept = Uint32Array.from({ length: n }, (_, i) => i);
  const length = edgeLength(source, kept, Math.abs(area), detail);
  // A coarse edge length can fold a small shape flat: halve it until the result is sound.
  for (let l = length; l >= 0.25; l /= 2) {
    const outline = resampleEvenly(source, kept, l);
    snapToGrid(outline.points);
    const result = refineUntilSimple(source, outline);
    if (result === source && findEdgeConflicts(source).length > 0) break;
    if (isSound(result, area)) return { points: result === source ? new Float64Array(source) : result };
  }
  if (findEdgeConflicts(source).length === 0) return { points: source };
  throw new HoneError('SELF_CROSSING_STROKE', 'the contour crosses itself and could not be made a simple polygon');
}

/** The detail scheme's edge length in pixels (see `simplifyContour`). */
function edgeLength(points: Float64Array, kept: Uint32Array, area: number, detail: number): number {
  let perimeter = 0;
  for (let j = 0; j < kept.length; j++) {
    const a = kept[j];
    const b = kept[(j + 1) % kept.length];
    perimeter += Math.hypot(points[2 * b] - points[2 * a], points[2 * b + 1] - points[2 * a + 1]);
  }
  const s = 2 ** (1 - 2 * detail);
  const meanWidth = (2 * area) / perimeter;
  const wanted = s * Math.min(Math.sqrt(area) / 28, meanWidth / 3);
  return Math.min(Math.max(wanted, 1), 8 * s);
}

/** At least 3 points, the same orientation as the input and a tenth of its area or more. */
function isSound(points: Float64Array, inputArea: number): boolean {
  if (points.length < 6) return false;
  const a = signedArea(points);
  return Math.sign(a) === Math.sign(inputArea) && Math.abs(a) >= 0.1 * Math.abs(inputArea);
}

function diagonal2(points: Float64Array): number {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < points.length; i += 2) {
    x0 = Math.min(x0, points[i]);
    x1 = Math.max(x1, points[i]);
    y0 = Math.min(y0, points[i + 1]);
    y1 = Math.max(y1, points[i + 1]);
  }
  return (x1 - x0) ** 2 + (y1 - y0) ** 2;
}

/**
 * Rounds coordinates to 1/64 px, in place. Points resampled along one straight chord are otherwise
 * collinear up to rounding noise, the near-degenerate input on which delaunator's floating-point
 * in-circle flips and then Constrainautor fail (about 0.3% of random thin-limbed blobs without it).
 */
function snapToGrid(points: Float64Array): Float64Array {
  for (let i = 0; i < points.length; i++) points[i] = Math.round(points[i] * 64) / 64;
  return points;
}
