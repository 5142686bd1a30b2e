import { z } from 'zod';

const finite = z.number().finite();
/** A point `[x, y]` in image pixels (origin top-left, y down). */
const point = z.tuple([finite, finite]);

/**
 * zod schema of one skeleton edit. Every edit names its joint or bone by a position in image pixels (the
 * joint's place, or a point on the bone, in the skeleton as the edits before it left it), never by an id, so
 * that the list replays on the skeleton of another detail level (`applySkeletonEdits`).
 * - `moveJoint`: the joint nearest `at` moves to `to`.
 * - `addJoint`: the bone nearest `at` is split by a new bend joint at the foot of the perpendicular from `at`.
 * - `removeJoint`: the joint nearest `at` goes: a bend joint (degree 2) merges its two bones, an end joint
 *   drops its bone (the twig); a branch joint cannot be removed.
 * - `mergeBones`: the two bones meeting at the degree-2 joint nearest `at` become one.
 * - `setRoot`: the joint nearest `at` becomes the root of the bone hierarchy.
 */
export const skeletonEditSchema = z.discriminatedUnion('type', [
  z.object({ type: z.literal('moveJoint'), at: point, to: point }),
  z.object({ type: z.literal('addJoint'), at: point }),
  z.object({ type: z.literal('removeJoint'), at: point }),
  z.object({ type: z.literal('mergeBones'), at: point }),
  z.object({ type: z.literal('setRoot'), at: point }),
]);

/** zod schema of a project's skeleton edit list, replayed in order after every pipeline run. */
export const skeletonEditsSchema = z.array(skeletonEditSchema).max(100000);

/** One skeleton edit (plain JSON data; see {@link skeletonEditSchema}). */
export type SkeletonEdit = z.infer<typeof skeletonEditSchema>;

/** The names of the edit kinds. */
export type SkeletonEditType = SkeletonEdit['type'];
