import type { ChordalAxis, ClassifiedMesh, Contour, ContourSet, Mask, MaskMethod, Picture, Skeleton } from '../types.ts';
import { computeMask, type MaskOptions } from '../mask/computeMask.ts';
import { traceContours } from '../contour/traceContours.ts';
import { strokeToContour } from '../stroke/strokeToContour.ts';
import type { SkeletonOptions } from '../skeleton/buildSkeleton.ts';
import { HoneError } from '../errors.ts';
import { rigPiece } from './rigPiece.ts';
import { splitPieces } from './splitPieces.ts';
import type { PieceAttachment } from './attachPiece.ts';
import { findInnerLines } from '../cuts/findInnerLines.ts';
import { lapTime, now } from './lapTime.ts';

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
  /**
   * Honour the shape's holes: the CDT leaves them empty, so the axis and the skeleton go round each hole (a
   * loop, cut for picking where it is thinnest: `findLoopCuts`), and a hand on the hip is not fused to the body
   * through triangles that are not in the picture. Default true: the whole pipeline handles holes
   * (`refineMesh` meshes every ring, `buildBoneHierarchy` cuts each loop at the bone farthest from the root).
   * With false the CDT is the paper's outer-contour-only one (holes triangulated over as if filled).
   */
  readonly holes?: boolean;
  /**
   * Open each small hole where two parts touch (a hand pressed against a leg) into the outline by a thin bridge at the
   * contact (`openContactHoles`), so both parts keep their own limb and end joint. Default true; false keeps every hole
   * (the skeleton then loops round it). Projects written before this switch existed are rebuilt with false.
   */
  readonly openContacts?: boolean;
  /** Smallest hole honoured, in square pixels of its simplified polygon; smaller ones are filled. Default 3 (one-pixel holes are noise). */
  readonly minHoleArea?: number;
  /** Where to cut the skeleton's loops for picking: points `[x0, y0, ...]` in image pixels, one per loop (see `findLoopCuts`). Default: where each loop is thinnest. */
  readonly loopCuts?: Float64Array;
  /**
   * Keep every piece of the picture at least `minPieceArea` of the largest one, each with its own contour,
   * CDT, axis and skeleton (`Rig.pieces`). Default false: the main (largest) piece only, as the paper's one
   * character; the rig's top-level fields are the main piece either way.
   */
  readonly pieces?: boolean;
  /** With `pieces`: pieces smaller than this fraction of the largest piece's area are specks and dropped. Default 0.02. */
  readonly minPieceArea?: number;
  /**
   * Cut strokes, each a polyline `[x0, y0, x1, y1, ...]` in image pixels: where one runs inside the shape it becomes
   * a slit of the CDT (`placeCuts`), so the part it outlines (an arm drawn over the body) becomes a limb of its own.
   * Default none: the paper's pipeline exactly.
   */
  readonly cuts?: readonly Float64Array[];
  /**
   * Find the lines drawn inside the silhouette of a line drawing (`findInnerLines`) and use them as cuts too.
   * Only for the `'ink'` mask method (drawings on paper); default true.
   */
  readonly innerLines?: boolean;
  /** A cut's end at most this many pixels from the outline is joined to it (see `placeCuts`). Default max(8, 2 × mean polygon edge), raised to reach inner lines. */
  readonly cutSnap?: number;
}

/** One separate piece of the character (the main body, a detached hat or sword), all in image pixels. */
export interface RigPiece {
  /** The traced contours (outer and holes) before simplification. */
  readonly contours: ContourSet;
  /** The outer polygon used for the CDT (simplified and resampled). */
  readonly polygon: Contour;
  /** The hole polygons honoured by the CDT (simplified); their points follow the polygon's in `mesh.vertices`. */
  readonly holes: readonly Contour[];
  /** The contour CDT with Teddy's triangle classes. */
  readonly mesh: ClassifiedMesh;
  /** Teddy's chordal axis after pruning (one cycle per hole). */
  readonly axis: ChordalAxis;
  /** The skeleton (one loop per hole). */
  readonly skeleton: Skeleton;
  /** The user's loop cuts (from `RigOptions.loopCuts`): `[a0, b0, ...]` mesh vertex ids of chords (`findLoopCuts`); empty: picking cuts each loop itself. */
  readonly loopCuts: Uint32Array;
  /** The piece's area in square pixels (polygon minus holes). */
  readonly area: number;
  /** The centre lines of the cuts made into this piece (`placeCuts`), `[x0, y0, ...]` image pixels each; empty without cuts. */
  readonly cuts: readonly Float64Array[];
  /**
   * The bridges that opened holes where two parts touch (`openContactHoles`), `[ox, oy, hx, hy]` image pixels each: from
   * the outline's notch to the hole. Absent when none was opened.
   */
  readonly contacts?: readonly Float64Array[];
}

/**
 * Everything the pipeline found for one character, all in image pixels (origin top-left, y down). The
 * piece fields (contours, polygon, holes, mesh, axis, skeleton, loopCuts) are the MAIN piece's: the mesh
 * is the contour-only CDT that pick works on (vertices: the polygon's points, then each hole's); holes are
 * the holes honoured (none with `holes: false`); `loopCuts` go to `pickPart` (empty: it cuts each loop where it is thinnest).
 */
export interface Rig extends Omit<RigPiece, 'area'> {
  /** Picture (or canvas) width in pixels. */
  readonly width: number;
  /** Picture (or canvas) height in pixels. */
  readonly height: number;
  /** How the foreground was found; `'stroke'` when the input was a drawn outline. */
  readonly source: MaskMethod | 'stroke';
  /** The foreground mask of the main piece the contours were traced from; absent for a drawn stroke. */
  readonly mask?: Mask;
  /** Every piece, largest first; `pieces[0]` is the main piece (the top-level fields). One entry unless `pieces` was asked. */
  readonly pieces: readonly RigPiece[];
  /** Pieces attached to bones of other pieces (`attachPiece`); empty as built. */
  readonly attachments: readonly PieceAttachment[];
  /** With `pieces`: the mask of every piece kept (specks dropped), what posing all the pieces draws from (`posePieces`). */
  readonly piecesMask?: Mask;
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
 * Runs the paper's pipeline on a picture: mask → contour → polygon → CDT → chordal axis → skeleton, per piece.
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
  const maskOptions: MaskOptions = options.pieces ? { ...options.mask, keepPieces: true, minPieceArea: options.minPieceArea ?? options.mask?.minPieceArea } : (options.mask ?? {});
  const { mask, method, runs } = computeMask(picture, maskOptions);
  t = lapTime(timings, 'mask', t);
  const cutOptions = withInnerLines(picture, mask, method, options);
  if (!options.pieces) {
    // The mask step's runs spare the contour step its own pass over the mask.
    const main = rigPiece(traceContours(mask, runs), cutOptions, timings, t);
    return rigOf(picture.width, picture.height, method, [main], mask);
  }
  const masks = splitPieces(mask);
  const pieces = masks.map((pieceMask, i) => rigPiece(traceContours(pieceMask), cutOptions, i === 0 ? timings : undefined, t));
  return { ...rigOf(picture.width, picture.height, method, pieces, masks[0]), piecesMask: mask };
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
  const t = now();
  const outer = strokeToContour(points);
  return rigOf(width, height, 'stroke', [rigPiece({ outer, holes: [] }, options, timings, t)], undefined);
}

function rigOf(width: number, height: number, source: Rig['source'], pieces: RigPiece[], mask: Mask | undefined): Rig {
  const main = pieces[0];
  const { contours, polygon, holes, mesh, axis, skeleton, loopCuts, cuts, contacts } = main;
  const rig: Rig = { width, height, source, contours, polygon, holes, mesh, axis, skeleton, loopCuts, cuts, ...(contacts ? { contacts } : {}), pieces, attachments: [] };
  return mask ? { ...rig, mask } : rig;
}

/** The options with the drawing's inner lines added to its cuts (ink drawings, unless `innerLines: false`). */
function withInnerLines(picture: Picture, mask: Mask, method: MaskMethod, options: RigOptions): RigOptions {
  if (method !== 'ink' || options.innerLines === false) return options;
  const inner = findInnerLines(picture, mask);
  if (inner.lines.length === 0) return options;
  const cutSnap = Math.max(options.cutSnap ?? 0, inner.gap + 4);
  return { ...options, cuts: [...(options.cuts ?? []), ...inner.lines], cutSnap };
}
