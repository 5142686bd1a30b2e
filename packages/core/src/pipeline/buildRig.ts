import type { ChordalAxis, ClassifiedMesh, Contour, ContourSet, Mask, MaskMethod, Picture, Skeleton } from '../types.ts';
import { computeMask, type MaskOptions } from '../mask/computeMask.ts';
import { traceContours } from '../contour/traceContours.ts';
import { simplifyContour } from '../polygon/simplifyContour.ts';
import { strokeToContour } from '../stroke/strokeToContour.ts';
import { triangulatePolygon } from '../triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../triangulate/classifyTriangles.ts';
import { extractChordalAxis } from '../axis/extractChordalAxis.ts';
import { buildSkeleton, type SkeletonOptions } from '../skeleton/buildSkeleton.ts';
import { HoneError } from '../errors.ts';

/** Options for the whole pipeline, merged over complete defaults. */
export interface RigOptions {
  /** Level of detail of the polygon in [0, 1]: 0 = coarse (few, long edges), 1 = fine. Default 0.5. */
  readonly detail?: number;
  /** Options of the mask step. */
  readonly mask?: MaskOptions;
  /** Options of the skeleton step (significance pruning, bend joints). */
  readonly skeleton?: SkeletonOptions;
  /** Largest picture accepted, in pixels (width × height). Default 4096 × 4096. */
  readonly maxPixels?: number;
}

/** Everything the pipeline found for one character, all in image pixels (origin top-left, y down). */
export interface Rig {
  /** Picture (or canvas) width in pixels. */
  readonly width: number;
  /** Picture (or canvas) height in pixels. */
  readonly height: number;
  /** How the foreground was found; `'stroke'` when the input was a drawn outline. */
  readonly source: MaskMethod | 'stroke';
  /** The foreground mask the contours were traced from; absent for a drawn stroke. */
  readonly mask?: Mask;
  /** The traced contours (outer and holes) before simplification. */
  readonly contours: ContourSet;
  /** The outer polygon used for the CDT (simplified and resampled). */
  readonly polygon: Contour;
  /** The hole polygons (simplified), kept as data. */
  readonly holes: readonly Contour[];
  /** The contour-only CDT with Teddy's triangle classes: the mesh that pick works on. */
  readonly mesh: ClassifiedMesh;
  /** Teddy's chordal axis after pruning. */
  readonly axis: ChordalAxis;
  /** The skeleton: end, branch and bend joints joined by straight bones. */
  readonly skeleton: Skeleton;
}

/** Stage timings in milliseconds, filled in by `buildRig` when given. */
export interface RigTimings {
  mask: number;
  contour: number;
  triangulate: number;
  axis: number;
  skeleton: number;
}

/** Default largest picture: 4096 × 4096 pixels. */
export const defaultMaxPixels = 4096 * 4096;

/**
 * Runs the paper's pipeline on a picture: mask → contour → polygon → CDT → chordal axis → skeleton.
 * @throws HoneError `PICTURE_TOO_LARGE`, `NO_FOREGROUND`, `ALL_FOREGROUND`, `TRIANGULATION_FAILED`.
 * @example const rig = buildRig({ width, height, data }); rig.skeleton.joints
 */
export function buildRig(picture: Picture, options: RigOptions = {}, timings?: RigTimings): Rig {
  const maxPixels = options.maxPixels ?? defaultMaxPixels;
  if (picture.width * picture.height > maxPixels) {
    throw new HoneError(
      'PICTURE_TOO_LARGE',
      `picture is ${picture.width}×${picture.height} pixels; the limit is ${maxPixels} pixels (e.g. 4096×4096)`,
    );
  }
  let t = now();
  const { mask, method } = computeMask(picture, options.mask);
  t = lap(timings, 'mask', t);
  const contours = traceContours(mask);
  return { ...finishRig(picture.width, picture.height, method, contours, options, timings, t), mask };
}

/**
 * Runs the pipeline on a closed freehand stroke instead of a picture.
 * @param points `[x0, y0, x1, y1, ...]` in drawing order, canvas pixels (origin top-left, y down).
 * @param width Canvas width in pixels (for the rig's frame).
 * @param height Canvas height in pixels.
 * @throws HoneError `TOO_FEW_POINTS`, `BAD_COORDINATES`, `SELF_CROSSING_STROKE`, `TRIANGULATION_FAILED`.
 */
export function buildRigFromStroke(
  points: Float64Array,
  width: number,
  height: number,
  options: RigOptions = {},
  timings?: RigTimings,
): Rig {
  let t = now();
  const outer = strokeToContour(points);
  const contours: ContourSet = { outer, holes: [] };
  return finishRig(width, height, 'stroke', contours, options, timings, t);
}

function finishRig(
  width: number,
  height: number,
  source: Rig['source'],
  contours: ContourSet,
  options: RigOptions,
  timings: RigTimings | undefined,
  t: number,
): Rig {
  const detail = options.detail ?? 0.5;
  const polygon = simplifyContour(contours.outer, { detail });
  const holes = contours.holes.map((hole) => simplifyContour(hole, { detail }));
  t = lap(timings, 'contour', t);
  // The paper triangulates the outer contour only; holes are kept as data (issue 6 honours them).
  const mesh = classifyTriangles(triangulatePolygon(polygon));
  t = lap(timings, 'triangulate', t);
  const axis = extractChordalAxis(mesh);
  t = lap(timings, 'axis', t);
  const skeleton = buildSkeleton(axis, mesh, options.skeleton);
  lap(timings, 'skeleton', t);
  return { width, height, source, contours, polygon, holes, mesh, axis, skeleton };
}

function now(): number {
  return globalThis.performance.now();
}

function lap(timings: RigTimings | undefined, stage: keyof RigTimings, start: number): number {
  const end = now();
  if (timings) timings[stage] = end - start;
  return end;
}
