/**
 * The document a rig fresh from the pipeline replaces the current one with: the previous rig's (or a
 * project's) skeleton edits, piece attachments and part depths replayed on it, and what the status line says.
 */
import type { PictureInfo, RigData, Snapshot } from '../model/types.ts';
import { attachmentsOf, withAttachments, type SavedLayer } from '../project/projectExtras.ts';
import { editRootOf, skeletonEditsOf, skippedEditsOf, withSkeletonEdits } from '../tools/skeleton/editedRig.ts';
import { changedDepth, type PartDepth } from './partDepth.ts';
import { restoredSnapshot, type Restore } from './restoredSnapshot.ts';

/** How a rig replaces the document: what it is of, and what of the document it keeps. */
export interface Replacing {
  /** What the status line says when nothing else needs saying. */
  readonly label: string;
  readonly picture: PictureInfo;
  readonly detail: number;
  /** A project's state to open the rig with. */
  readonly restore?: Restore;
  /** Keep the current rig's skeleton edits, attachments and part depths (a re-run at another detail or with a new cut). */
  readonly keepEdits: boolean;
}

/** The replacing snapshot, its rig with the edits replayed, the notice, and the part depths to restore on that rig. */
export interface Replacement {
  readonly snapshot: Snapshot;
  readonly rig: RigData;
  readonly notice: string;
  /** Changed depths `[x, y, layer]` per triangle, to set on `rig` once it is the document's (none: the default order). */
  readonly depth: readonly SavedLayer[];
}

/** What replaces `before` (whose part depths are `depthBefore`) when `rig` comes back from the pipeline. */
export function replacedSnapshot(before: Snapshot, rig: RigData, how: Replacing, depthBefore: PartDepth | null): Replacement {
  const { restore, keepEdits } = how;
  // The skeleton edits replay on the new rig (another detail keeps them where they still make sense).
  const edits = restore?.skeletonEdits ?? (keepEdits ? skeletonEditsOf(before.rig) : []);
  // So do the pieces' attachments and the changed depths of cut parts (a project's, or the rig's before a re-run).
  const attachments = restore?.attachments ?? (keepEdits ? attachmentsOf(before.rig) : []);
  const depth = restore?.partLayers ?? (keepEdits ? changedDepth(before.rig, depthBefore) : []);
  const linked = withAttachments(withSkeletonEdits(rig, edits), attachments);
  const edited = linked.rig;
  let notice = how.label;
  const after = restoredSnapshot(how.picture, edited, how.detail, restore, (note) => (notice = note));
  const skipped = skippedEditsOf(edited).length;
  if (edits.length > 0) notice = `${notice} — ${edits.length - skipped} of ${edits.length} skeleton edit(s) applied${skipped ? `, ${skipped} skipped (${edited.pieces ? 'not on several pieces: turn Pieces off' : 'no such joint at this detail'})` : ''}`;
  if (linked.skipped > 0) notice = `${notice} — ${linked.skipped} attachment(s) left out (no such piece)`;
  return { snapshot: { ...after, rootJoint: editRootOf(edited) ?? after.rootJoint }, rig: edited, notice, depth };
}
