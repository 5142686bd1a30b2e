import type { SkeletonEdit } from '../../../../core/src/edit/skeletonEditsSchema.ts';
import type { ReplaceCommand, Snapshot } from '../../model/types.ts';
import { editRootOf, skeletonEditsOf, skippedEditsOf, withSkeletonEdits } from './editedRig.ts';

/** What a skeleton edit made: the undoable command, or why it could not be made. */
export type SkeletonEditOutcome = { readonly command: ReplaceCommand } | { readonly skipped: string };

/** Labels of the edits, for undo and the status line. */
export const editLabels: Record<SkeletonEdit['type'], string> = {
  moveJoint: 'move joint',
  addJoint: 'add joint',
  removeJoint: 'remove joint',
  mergeBones: 'merge bones',
  setRoot: 'set root',
};

/**
 * The command that appends `edit` to the snapshot's skeleton edits (a swap of snapshots, so undo is a swap
 * back), or why the edit does not apply. Bone ids may change, so the pose is cleared; the joint limits are kept
 * only while the bones stay the same; the root is the last `setRoot` edit's, else the old root where it still is.
 */
export function skeletonEditCommand(s: Snapshot, edit: SkeletonEdit): SkeletonEditOutcome {
  if (!s.rig) return { skipped: 'there is no skeleton to edit' };
  const edits = [...skeletonEditsOf(s.rig), edit];
  const rig = withSkeletonEdits(s.rig, edits);
  const skip = skippedEditsOf(rig).find((x) => x.index === edits.length - 1);
  if (skip) return { skipped: skip.reason };
  const sameBones = rig.skeleton.bones.length === s.rig.skeleton.bones.length && rig.skeleton.bones.every((b, i) => b === s.rig!.skeleton.bones[i]);
  const rootJoint = editRootOf(rig) ?? samePlace(s, rig.skeleton.joints);
  const after: Snapshot = { ...s, rig, pose: [], rootJoint, limits: sameBones ? s.limits : undefined };
  return { command: { type: 'replace', label: editLabels[edit.type], before: s, after } };
}

/** The joint of `joints` at the place of the snapshot's root joint, or undefined (then the default root). */
function samePlace(s: Snapshot, joints: Float64Array): number | undefined {
  const old = s.rootJoint;
  if (old === undefined || !s.rig) return undefined;
  const x = s.rig.skeleton.joints[2 * old];
  const y = s.rig.skeleton.joints[2 * old + 1];
  for (let j = 0; j < joints.length >> 1; j++) if (joints[2 * j] === x && joints[2 * j + 1] === y) return j;
  return undefined;
}
