import type { Contour } from '../types.ts';
import { HoneError } from '../errors.ts';
import { signedArea } from '../math/polygonArea.ts';
import { douglasPeuckerAt, douglasPeuckerClosed } from './douglasPeuckerClosed.ts';
import { findEdgeConflicts } from './findEdgeConflicts.ts';
import { refineUntilSimple } from './refineUntilSimple.ts';
import { resampleEvenly } from './resampleEvenly.ts';
import { separateRepeatedPoints } from './separateRepeatedPoints.ts';
import { canonicalStart } from './canonicalStart.ts';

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
 * 0. The outline is made to start at a point chosen from its geometry (`canonicalStart`: the point farthest
 *    from its centroid), so that a translated or turned outline gives the same polygon, moved.
 * 1. Zero-width parts (a 1-pixel neck or spur, whose points the tracer passes twice) are opened by a
 *    fifth of a pixel (`separateRepeatedPoints`), so the outline is a simple polygon.
 * 2. Pixel staircase noise is removed by Douglas–Peucker with tolerance `1 − d / 2` pixels (0.75 at d = 0.5).
 * 3. The edge length is `L = max(s · min(√A / 28, w / 3), 1)`, where `s = 2^(1 − 2d)` (2, 1, ½ at d = 0, ½, 1),
 *    A is the enclosed area and `w = 2A / perimeter` the shape's mean width (a stick figure's limb width; the
 *    perimeter of step 2's polyline): edges follow the size of the shape but stay well below the width of its
 *    limbs, so the chordal axis still sees thin limbs. No cap in pixels: the picture scaled ×2 is sampled as
 *    the original scaled (about as many points), which a cap would break for big shapes.
 * 3b. Where `L / 3` exceeds step 2's tolerance, Douglas–Peucker runs again from the traced outline with tolerance
 *    `L / 3`: what counts as noise then grows with the shape, so the picture scaled ×2 is smoothed as the original,
 *    scaled (a 1 px notch at ×1 and its 2 px copy at ×2, a sprite's toe, go alike), and its polyline is as long
 *    (about as many points; with the pixel tolerance alone the ×2 polyline keeps more of its 2-pixel staircase, is
 *    6–8 % longer, and the samples drift along it). A detail within a third of an edge is below the sampling anyway.
 *    The two tolerances meet at `L` = 2.25 px at d = ½ (about a kenney sprite's), so the switch is continuous.
 * 3c. The polyline is resampled at equal arc length, `round(perimeter / L)` edges.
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
  // Start where the shape says, not where the tracer began: translating or turning the picture then gives the
  // same polygon, moved (Douglas–Peucker and the resampling both depend on the start).
  const source = snapToGrid(separateRepeatedPoints(rotateOutline(input, canonicalStart(input))));
  // Each point's strength lets step 3b's larger tolerance pick its points without running Douglas–Peucker again.
  const strength = new Float64Array(n);
  const pixelKept = keptOrAll(douglasPeuckerClosed(source, 1 - detail / 2, strength), n);
  const length = edgeLength(source, pixelKept, Math.abs(area), detail);
  // Noise grows with the shape (step 3b): a third of an edge, once that exceeds the pixel tolerance.
  const tolerance = length / 3;
  const kept = tolerance > 1 - detail / 2 ? keptOrAll(douglasPeuckerAt(strength, tolerance), n) : pixelKept;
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

/** Douglas–Peucker's kept indices, or all `n` points when it kept fewer than 3 (a tiny shape). */
function keptOrAll(kept: Uint32Array, n: number): Uint32Array {
  return kept.length >= 3 ? kept : Uint32Array.from({ length: n }, (_, i) => i);
}

/** The closed outline started at point `start` instead of point 0, order kept (a new array). */
function rotateOutline(points: Float64Array, start: number): Float64Array {
  const out = new Float64Array(points.length);
  out.set(points.subarray(2 * start));
  out.set(points.subarray(0, 2 * start), points.length - 2 * start);
  return out;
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
  // No cap in pixels: a cap would sample a big shape more finely than its half-size copy, scaled.
  return Math.max(s * Math.min(Math.sqrt(area) / 28, meanWidth / 3), 1);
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
