import type { ChordalAxis, Skeleton, TriMesh } from '../types.ts';
import { checkSkeleton } from '../check/checkSkeleton.ts';
import { HoneError } from '../errors.ts';
import type { SkeletonEdit } from './skeletonEditsSchema.ts';
import { toWorkingSkeleton, type WorkingSkeleton } from './toWorkingSkeleton.ts';
import { fromWorkingSkeleton } from './fromWorkingSkeleton.ts';
import { cloneWorkingSkeleton } from './cloneWorkingSkeleton.ts';
import { findJointNear, type EditReach } from './findJointNear.ts';
import { findBoneNear } from './findBoneNear.ts';
import { moveJoint } from './moveJoint.ts';
import { splitBone } from './splitBone.ts';
import { removeJoint } from './removeJoint.ts';

/** What the edits apply to: the pipeline's skeleton, the axis it was built on and the contour CDT (a `Rig` is one). */
export interface EditableRig {
  readonly skeleton: Skeleton;
  readonly axis: ChordalAxis;
  readonly mesh: TriMesh;
}

/** An edit that was not made, and why (one readable sentence). */
export interface SkippedEdit {
  /** Its index in the edit list. */
  readonly index: number;
  readonly edit: SkeletonEdit;
  readonly reason: string;
}

/** The edited skeleton and what became of each edit. */
export interface SkeletonEditResult {
  /** The skeleton after the edits that applied; the input skeleton itself when none did. It passes `checkSkeleton` with the mesh. */
  readonly skeleton: Skeleton;
  /** The root joint the last applied `setRoot` chose (an id into the edited skeleton), or undefined: the hierarchy's default. */
  readonly root: number | undefined;
  /** Indices of the edits made, ascending. */
  readonly applied: readonly number[];
  /** The edits not made, with reasons, ascending by index. */
  readonly skipped: readonly SkippedEdit[];
}

/**
 * Replays a list of skeleton edits, in order, on the skeleton of a freshly run pipeline.
 *
 * Each edit finds its joint (or bone) by position: the joint nearest the edit's point within reach of it
 * (`reach` × the local width of the shape there, at least `minReach` pixels); so at another detail level it
 * finds "the same" joint, or none and is skipped. An edit is also skipped when it cannot be made (a branch
 * joint cannot be removed; a joint cannot go outside the character) or when its result would not pass
 * `checkSkeleton` (with the mesh; cycles only when the input has them): the result is always a sound skeleton
 * that `pickPart`, `buildBoneHierarchy` and the skinning accept. Edited joints do not sit on their axis vertex
 * any more (that is the point of moving them), so the result is not checked against the axis.
 * @param rig The skeleton, its chordal axis and the contour CDT (image pixels, origin top-left, y down).
 * @param edits The edits, oldest first (see `skeletonEditSchema`).
 * @param reach How near an edit's point must be to its joint or bone. Default `{ reach: 0.5, minReach: 2 }`.
 * @returns The edited skeleton, the root joint chosen, and which edits were made or skipped.
 * @throws HoneError `BAD_ARGUMENT` when the input skeleton itself does not pass `checkSkeleton`.
 * @example const { skeleton, skipped } = applySkeletonEdits(rig, [{ type: 'moveJoint', at: [120, 80], to: [126, 84] }])
 */
export function applySkeletonEdits(rig: EditableRig, edits: readonly SkeletonEdit[], reach: Partial<EditReach> = {}): SkeletonEditResult {
  const fullReach: EditReach = { reach: reach.reach ?? 0.5, minReach: reach.minReach ?? 2 };
  if (edits.length === 0) return { skeleton: rig.skeleton, root: undefined, applied: [], skipped: [] };
  const allowCycles = rig.skeleton.bones.length >> 1 >= rig.skeleton.jointKinds.length;
  const inputProblems = checkSkeleton(rig.skeleton, { mesh: rig.mesh, allowCycles });
  if (inputProblems.length > 0) throw new HoneError('BAD_ARGUMENT', `the skeleton to edit is not sound: ${inputProblems[0]}`);
  let w = toWorkingSkeleton(rig.skeleton, rig.axis);
  let root: number | undefined;
  const applied: number[] = [];
  const skipped: SkippedEdit[] = [];
  edits.forEach((edit, index) => {
    const trial = cloneWorkingSkeleton(w);
    const outcome = applyOne(trial, rig, edit, fullReach);
    if (typeof outcome === 'string') {
      skipped.push({ index, edit, reason: outcome });
      return;
    }
    const problems = checkSkeleton(fromWorkingSkeleton(trial), { mesh: rig.mesh, allowCycles });
    if (problems.length > 0) {
      skipped.push({ index, edit, reason: `it would break the skeleton: ${problems[0]}` });
      return;
    }
    w = trial;
    root = outcome.root === 'keep' ? root : outcome.root === 'renumber' ? renumbered(root, outcome.removed) : outcome.root;
    applied.push(index);
  });
  if (applied.length === 0) return { skeleton: rig.skeleton, root: undefined, applied, skipped };
  return { skeleton: fromWorkingSkeleton(w), root, applied, skipped };
}

/** What one edit did to the root: kept it, chose a joint, or removed joint `removed` (ids above it move down). */
type Outcome = { root: 'keep' } | { root: number } | { root: 'renumber'; removed: number };

/** Makes one edit on `w` in place; a string says why it was not made. */
function applyOne(w: WorkingSkeleton, rig: EditableRig, edit: SkeletonEdit, reach: EditReach): Outcome | string {
  const [x, y] = edit.at;
  if (edit.type === 'addJoint') {
    const at = findBoneNear(w, rig.axis, x, y, reach);
    if (!at) return `no bone near (${round(x)}, ${round(y)})`;
    return splitBone(w, rig.axis, rig.mesh, at) ?? { root: 'keep' };
  }
  const j = findJointNear(w, x, y, reach);
  if (j < 0) return `no joint near (${round(x)}, ${round(y)})`;
  switch (edit.type) {
    case 'moveJoint':
      return moveJoint(w, rig.mesh, j, edit.to[0], edit.to[1]) ?? { root: 'keep' };
    case 'setRoot':
      return { root: j };
    case 'mergeBones': {
      const degree = w.bones.reduce((n, b) => n + (b === j ? 1 : 0), 0);
      if (degree !== 2) return `joint ${j} joins ${degree} bone(s), not 2: there is nothing to merge`;
      return removeJoint(w, j) ?? { root: 'renumber', removed: j };
    }
    case 'removeJoint':
      return removeJoint(w, j) ?? { root: 'renumber', removed: j };
  }
}

function renumbered(root: number | undefined, removed: number): number | undefined {
  if (root === undefined || root === removed) return undefined;
  return root > removed ? root - 1 : root;
}

function round(v: number): number {
  return Math.round(v * 10) / 10;
}
