import { z } from 'zod';

/** The project format version this Hone writes. Older versions are migrated on load (`migrateProject`). */
export const projectVersion = 1;

const easing = z.enum(['linear', 'ease-in', 'ease-out', 'ease-in-out', 'step']);
const time = z.number().min(0).finite();
const finite = z.number().finite();
const byTime = (keys: readonly { time: number }[]) => keys.every((k, i) => i === 0 || k.time > keys[i - 1].time);
const keysOf = <T extends z.ZodType<{ time: number }>>(key: T) => z.array(key).refine(byTime, 'keys must be sorted by time, without repeats');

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
  pins: z.array(z.object({ id: z.int().min(0), keys: keysOf(z.object({ time, x: finite, y: finite, easing })) })),
});

/** zod schema of the current project file (version 1). */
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
  }),
  /** Edits to the automatic skeleton (placeholder: always empty for now; kept so later versions can add them). */
  skeletonEdits: z.array(z.unknown()),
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
