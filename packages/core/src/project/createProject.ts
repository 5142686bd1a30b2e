import type { Animation } from '../animate/Animation.ts';
import { HoneError } from '../errors.ts';
import { bytesToBase64 } from './bytesToBase64.ts';
import { pngSize } from './pngSize.ts';
import { projectVersion, type Project } from './projectSchema.ts';

/** What a new project holds. */
export interface ProjectContents {
  /** The picture as PNG bytes. */
  readonly png: Uint8Array;
  /** Pipeline settings (defaults: detail 0.5, bend joints on, automatic root). */
  readonly detail?: number;
  readonly bendJoints?: boolean;
  readonly root?: number | null;
  readonly animation?: Animation | null;
  readonly poses?: Project['poses'];
  /** Skeleton edits (plain data of edit/skeletonEditsSchema.ts), replayed after every pipeline run. */
  readonly skeletonEdits?: NonNullable<Project['skeletonEdits']>;
  /** Joint limits, 2 per bone `[min0, max0, ...]` radians; NaN (or ±Infinity) = no bound. */
  readonly limits?: Float64Array | readonly number[];
  /** ARAP pins' rest positions `[x0, y0, ...]`, image pixels. */
  readonly pins?: Float64Array | readonly number[];
  /** Cut strokes, each `[[x, y], ...]` in image pixels. */
  readonly cuts?: readonly (readonly (readonly [number, number])[])[];
  /** Pipeline switches (`RigOptions`); each left out of the file when undefined. */
  readonly holes?: boolean;
  readonly openContacts?: boolean;
  readonly innerLines?: boolean;
  readonly pieces?: boolean;
  readonly minPieceArea?: number;
  /** Pieces hung on bones of other pieces (see `projectSchema`'s `attachments`). */
  readonly attachments?: NonNullable<Project['attachments']>;
  /** Changed depth of cut parts, `[x, y, layer]` per triangle (see `projectSchema`'s `partLayers`). */
  readonly partLayers?: NonNullable<Project['partLayers']>;
}

/**
 * Makes a project (current version) from a PNG picture, settings, poses, an animation, and the optional joint
 * limits, ARAP pins, cut strokes, skeleton edits, pipeline switches, piece attachments and changed part depths
 * (each left out of the file when empty or undefined).
 * @param contents The picture's PNG bytes and the rest.
 * @returns Plain data; write it with `serializeProject`.
 * @throws HoneError `NOT_A_PICTURE` when the bytes are not a PNG.
 * @example serializeProject(createProject({ png, animation: motion.animation }))
 */
export function createProject(contents: ProjectContents): Project {
  const size = pngSize(contents.png);
  if (!size) throw new HoneError('NOT_A_PICTURE', 'a project holds a PNG picture');
  return {
    format: 'hone-project',
    version: projectVersion,
    app: 'hone 0.1.0',
    picture: { mediaType: 'image/png', width: size.width, height: size.height, data: bytesToBase64(contents.png) },
    rig: { detail: contents.detail ?? 0.5, bendJoints: contents.bendJoints ?? true, root: contents.root ?? null, ...switchesOf(contents) },
    ...(contents.skeletonEdits && contents.skeletonEdits.length > 0 ? { skeletonEdits: structuredClone(contents.skeletonEdits) } : {}),
    ...(contents.limits ? { limits: limitPairs(contents.limits) } : {}),
    ...(contents.pins && contents.pins.length >= 2 ? { pins: pointPairs(contents.pins) } : {}),
    ...(contents.cuts && contents.cuts.length > 0 ? { cuts: contents.cuts.map((c) => c.map(([x, y]) => [x, y] as [number, number])) } : {}),
    ...(contents.attachments && contents.attachments.length > 0
      ? { attachments: contents.attachments.map((a) => ({ piece: a.piece, target: a.target, bone: a.bone, anchor: [a.anchor[0], a.anchor[1]] as [number, number] })) }
      : {}),
    ...(contents.partLayers && contents.partLayers.length > 0 ? { partLayers: contents.partLayers.map(([x, y, l]) => [x, y, l] as [number, number, number]) } : {}),
    poses: contents.poses ? contents.poses.map((p) => ({ name: p.name, angles: [...p.angles], root: [...p.root] })) : [],
    animation: contents.animation ? structuredClone(contents.animation) as Project['animation'] : null,
  };
}

/** The pipeline switches that were given (undefined ones are left out, so the file says only what was chosen). */
function switchesOf(c: ProjectContents): Partial<Pick<Project['rig'], 'holes' | 'openContacts' | 'innerLines' | 'pieces' | 'minPieceArea'>> {
  const out: { holes?: boolean; openContacts?: boolean; innerLines?: boolean; pieces?: boolean; minPieceArea?: number } = {};
  if (c.holes !== undefined) out.holes = c.holes;
  if (c.openContacts !== undefined) out.openContacts = c.openContacts;
  if (c.innerLines !== undefined) out.innerLines = c.innerLines;
  if (c.pieces !== undefined) out.pieces = c.pieces;
  if (c.minPieceArea !== undefined) out.minPieceArea = c.minPieceArea;
  return out;
}

/** `[min0, max0, ...]` as JSON pairs: a bound that is not finite (NaN, ±Infinity) is `null`. */
function limitPairs(limits: Float64Array | readonly number[]): [number | null, number | null][] {
  const bound = (v: number) => (Number.isFinite(v) ? v : null);
  const out: [number | null, number | null][] = [];
  for (let i = 0; i + 1 < limits.length; i += 2) out.push([bound(limits[i]), bound(limits[i + 1])]);
  return out;
}

function pointPairs(points: Float64Array | readonly number[]): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i + 1 < points.length; i += 2) out.push([points[i], points[i + 1]]);
  return out;
}
