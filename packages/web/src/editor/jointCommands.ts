/** The skeleton's undoable edits from the side panel and the Skeleton tool: the root, joint limits, and skeleton edits. */
import type { SkeletonEdit } from '../../../core/src/edit/skeletonEditsSchema.ts';
import { setLimitCommand, setRootCommand } from '../model/document.ts';
import { skeletonEditCommand } from '../tools/skeleton/skeletonEditCommand.ts';
import type { Editor } from './Editor.ts';

/** Hangs the hierarchy from `joint` (undefined: core's default); clears the pose (undoable). */
export function setRootJoint(editor: Editor, joint: number | undefined): void {
  const d = editor.deformation();
  if (!d) return;
  const cmd = setRootCommand(editor.current, joint, d.hierarchy.root);
  if (cmd) editor.commit(cmd);
}

/** Limits the local angle of the bone that joins `joint` to its parent to [min, max] radians (NaN: no bound). */
export function limitJoint(editor: Editor, joint: number, min: number, max: number): void {
  const d = editor.deformation();
  const bone = d ? d.hierarchy.jointBone[joint] : -1;
  if (!d || bone < 0) return;
  const cmd = setLimitCommand(editor.current, bone, d.hierarchy.boneHead.length, min, max);
  if (cmd) editor.commit(cmd);
}

/** The limits [min, max] (radians, NaN: none) of the bone joining `joint` to its parent, or null for the root. */
export function jointLimitOf(editor: Editor, joint: number): [number, number] | null {
  const d = editor.deformation();
  const bone = d ? d.hierarchy.jointBone[joint] : -1;
  if (!d || bone < 0) return null;
  const l = editor.current.limits;
  return l ? [l[2 * bone], l[2 * bone + 1]] : [NaN, NaN];
}

/** Appends a skeleton edit as one undoable step; returns why it was skipped, or null when made. */
export function commitSkeletonEdit(editor: Editor, edit: SkeletonEdit): string | null {
  const outcome = skeletonEditCommand(editor.current, edit);
  if ('skipped' in outcome) return outcome.skipped;
  editor.commit(outcome.command);
  return null;
}
