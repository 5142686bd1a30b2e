import type { SkeletonEdit } from '../../../../core/src/edit/skeletonEditsSchema.ts';
import type { RigData } from '../../model/types.ts';
import type { ImagePoint, ToolContext } from '../ToolState.ts';

/** A joint being dragged in the Skeleton tool, not yet committed: where it would go (image pixels). */
export interface SkeletonDraft {
  readonly joint: number;
  readonly x: number;
  readonly y: number;
}

/** What the Skeleton tool asks of the editor beyond the other tools' context. */
export interface SkeletonContext extends ToolContext {
  /** Appends an edit to the document's skeleton edits as one undoable step; returns why it was skipped, or null when made. */
  skeletonEdit(edit: SkeletonEdit): string | null;
  /** Shows (null: hides) a joint being dragged. */
  setSkeletonDraft(draft: SkeletonDraft | null): void;
  /** A clock in milliseconds (double clicks); tests pass their own. */
  now(): number;
}

/** Two presses this close in time (ms) and place (grab radii) are a double click. */
export const doubleClickMs = 400;

/** The joint of the rig's (rest) skeleton nearest p within `radius` image pixels, or null. */
export function restJointNear(rig: RigData | null, p: ImagePoint, radius: number): number | null {
  if (!rig) return null;
  const joints = rig.skeleton.joints;
  let best: number | null = null;
  let bestDistance = radius;
  for (let j = 0; j < joints.length >> 1; j++) {
    const d = Math.hypot(joints[2 * j] - p.x, joints[2 * j + 1] - p.y);
    if (d <= bestDistance) {
      best = j;
      bestDistance = d;
    }
  }
  return best;
}

/** Joint j's place in the rest skeleton, as an edit's point. */
export function restPlace(rig: RigData, j: number): [number, number] {
  return [rig.skeleton.joints[2 * j], rig.skeleton.joints[2 * j + 1]];
}
