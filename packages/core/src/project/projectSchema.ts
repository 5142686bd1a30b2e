import { z } from 'zod';
import { skeletonEditsSchema } from '../edit/skeletonEditsSchema.ts';

/** The project format version this Hone writes. Older versions are migrated on load (`migrateProject`). */
export const projectVersion = 2;

const easing = z.enum(['linear', 'ease-in', 'ease-out', 'ease-in-out', 'step']);
const time = z.number().min(0).finite();
const finite = z.number().finite();
const byTime = (keys: readonly { time: number }[]) => keys.every((k, i) => i === 0 || k.time > keys[i - 1].time);
const keysOf = <T extends z.ZodType<{ time: number }>>(key: T) => z.array(key).refine(byTime, 'keys must be sorted by time, without repeats');
/** A point `[x, y]` in image pixels. */
const point = z.tuple([finite, finite]);

/** zod schema of `Animation` (see animate/Animation.ts). */
export const animationSchema = z.object({
  name: z.string().max(200),
  duration: z.number().positive().finite(),
  fps: z.number().positive().max(240),
  loop: z.boolean(),
  boneCount: z.int().min(0),
  rotations: z.array(z.object({ bone: z.int().min(0), keys: keysOf(z.object({ time, angle: finite, easing })) })),
  figure: keysOf(z.object({ time, x: finite, y: finite, angle: finite, easing })),
  figurePivot: z.tuple([finite, finite]),
  ikTargets: z.array(z.object({ id: z.int().min(0), keys: keysOf(z.object({ time, x: finite, y: finite, easing })) })),
  pins: z.array(z.object({ id: z.int().min(0), keys: keysOf(z.object({ time, x: finite, y: finite, easing })), anchor: point.optional() })),
});

/** zod schema of the current project file (version 2; `migrateProject` brings versions 0 and 1 up to it). */
export const projectSchema = z.object({
  format: z.literal('hone-project'),
  version: z.literal(projectVersion),
  /** The program that wrote it, e.g. `hone 0.1.0` (informational). */
  app: z.string().optional(),
  /** The picture: PNG bytes in base64 (no `data:` prefix), its size in pixels. */
  picture: z.object({
    mediaType: z.literal('image/png'),
    width: z.int().positive(),
    height: z.int().positive(),
    data: z.string().min(1),
  }),
  /** Pipeline settings the rig is rebuilt with (`RigOptions`): detail in [0, 1], bend joints, root joint. */
  rig: z.object({
    detail: z.number().min(0).max(1),
    bendJoints: z.boolean(),
    root: z.int().min(0).nullable(),
    /** Honour the character's holes (`RigOptions.holes`). Absent: false. */
    holes: z.boolean().optional(),
    /** Open small holes where two parts touch into the outline (`RigOptions.openContacts`). Absent: false (files written before the switch existed were built without). */
    openContacts: z.boolean().optional(),
    /** Use a line drawing's inner lines as cuts (`RigOptions.innerLines`). Absent: true. */
    innerLines: z.boolean().optional(),
    /** Rig every separate piece (`RigOptions.pieces`). Absent: false, the main piece only. */
    pieces: z.boolean().optional(),
    /** With `pieces`: pieces under this fraction of the largest are specks, dropped (`RigOptions.minPieceArea`). Absent: 0.02. */
    minPieceArea: z.number().min(0).max(1).optional(),
  }),
  /** Edits to the automatic skeleton, replayed in order after every pipeline run (see edit/skeletonEditsSchema.ts); absent: none. */
  skeletonEdits: skeletonEditsSchema.optional(),
  /**
   * Joint limits, one `[min, max]` per bone in bone-id order: radians on the bone's local angle (its turn relative
   * to its parent, 0 = as at rest); `null` = no bound on that side. Absent: no limits.
   */
  limits: z.array(z.tuple([finite.nullable(), finite.nullable()])).optional(),
  /** ARAP pins: rest positions in image pixels; each holds the deformation-mesh vertex nearest it. Absent: none. */
  pins: z.array(point).optional(),
  /** Cut strokes: open polylines `[[x, y], ...]` (≥ 2 points) in image pixels, cutting the shape apart. Absent: none. */
  cuts: z.array(z.array(point).min(2)).optional(),
  /**
   * Pieces hung on a bone of another piece (as the rig JSON's `attachments`): indices into the rig's pieces (largest
   * first, 0 = the main piece), the bone an index into the target piece's own skeleton, the anchor on it at rest in
   * image pixels. Each piece hangs on at most one bone. Absent: none.
   */
  attachments: z
    .array(z.object({ piece: z.int().min(0), target: z.int().min(0), bone: z.int().min(0), anchor: point }).refine((a) => a.piece !== a.target, 'a piece cannot hang on itself'))
    .refine((list) => new Set(list.map((a) => a.piece)).size === list.length, 'a piece is attached more than once')
    .optional(),
  /**
   * The depth order of cut parts where the user changed it: one `[x, y, layer]` per contour-CDT triangle whose layer is
   * not its default (1 for a triangle a cut outlines, else 0): a point inside the triangle (image pixels) and its layer
   * (higher is drawn in front). Absent: every triangle at its default.
   */
  partLayers: z.array(z.tuple([finite, finite, z.int()])).optional(),
  /** Saved still poses: one local angle per bone (radians), the figure's affine (6 numbers). */
  poses: z.array(
    z.object({
      name: z.string().max(200),
      angles: z.array(finite),
      root: z.array(finite).length(6),
    }),
  ),
  /** The animation, or null. */
  animation: animationSchema.nullable(),
});

/** A project, as stored (plain JSON data). */
export type Project = z.infer<typeof projectSchema>;
