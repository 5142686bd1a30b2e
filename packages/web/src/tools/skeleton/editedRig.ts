/**
 * A rig with the user's skeleton edits applied: the pipeline's own rig stays beside it, so that the edit list
 * can be replayed from scratch (on undo, or on the rig of another detail level). All in full-resolution image
 * pixels (origin top-left, y down).
 */
import { applySkeletonEdits, type SkeletonEditResult, type SkippedEdit } from '../../../../core/src/edit/applySkeletonEdits.ts';
import type { SkeletonEdit } from '../../../../core/src/edit/skeletonEditsSchema.ts';
import type { RigData } from '../../model/types.ts';

/** Why skeleton edits are not made on a rig of several pieces (the status line shows it). */
export const piecesRefusal = 'skeleton editing does not work on several pieces yet: turn Pieces off to edit the skeleton';

/** A `RigData` whose skeleton is the pipeline's with `skeletonEdits` replayed on it. */
export interface EditedRig extends RigData {
  /** The rig as the pipeline made it. */
  readonly pipelineRig: RigData;
  /** The edits, oldest first, in the form they persist in (positions, not ids). */
  readonly skeletonEdits: readonly SkeletonEdit[];
  /** The edits that did not apply to this rig, with reasons. */
  readonly skippedEdits: readonly SkippedEdit[];
  /** The root a `setRoot` edit chose (joint id of the edited skeleton), or undefined. */
  readonly editRoot: number | undefined;
}

/** The rig with `edits` replayed on the pipeline's rig under it; the pipeline rig itself when there are none. */
export function withSkeletonEdits(rig: RigData, edits: readonly SkeletonEdit[]): RigData {
  const base = pipelineRigOf(rig);
  if (edits.length === 0) return base;
  const result = replay(base, edits);
  const edited: EditedRig = {
    ...base,
    skeleton: result.skeleton,
    pipelineRig: base,
    skeletonEdits: edits,
    skippedEdits: result.skipped,
    editRoot: result.root,
  };
  return edited;
}

/** The rig as the pipeline made it (the rig itself when it has no edits). */
export function pipelineRigOf(rig: RigData): RigData {
  return isEdited(rig) ? rig.pipelineRig : rig;
}

/** The skeleton edits of a rig (none for a rig straight from the pipeline, or no rig). */
export function skeletonEditsOf(rig: RigData | null | undefined): readonly SkeletonEdit[] {
  return rig && isEdited(rig) ? rig.skeletonEdits : [];
}

/** The edits that did not apply to this rig. */
export function skippedEditsOf(rig: RigData | null | undefined): readonly SkippedEdit[] {
  return rig && isEdited(rig) ? rig.skippedEdits : [];
}

/** The root a `setRoot` edit chose, or undefined. */
export function editRootOf(rig: RigData | null | undefined): number | undefined {
  return rig && isEdited(rig) ? rig.editRoot : undefined;
}

/** The edits replayed; a pipeline skeleton that core refuses to edit keeps every edit, all skipped, so none is lost. */
function replay(base: RigData, edits: readonly SkeletonEdit[]): SkeletonEditResult {
  // A rig of several pieces keeps each piece's id ranges (and the links) beside its merged skeleton; an edit would
  // renumber joints and bones under them, so edits wait (kept, all skipped) until Pieces is off.
  if (base.pieces) return { skeleton: base.skeleton, root: undefined, applied: [], skipped: edits.map((edit, index) => ({ index, edit, reason: piecesRefusal })) };
  try {
    return applySkeletonEdits(base, edits);
  } catch (e) {
    const reason = e instanceof Error ? e.message : String(e);
    return { skeleton: base.skeleton, root: undefined, applied: [], skipped: edits.map((edit, index) => ({ index, edit, reason })) };
  }
}

function isEdited(rig: RigData): rig is EditedRig {
  return 'pipelineRig' in rig;
}
