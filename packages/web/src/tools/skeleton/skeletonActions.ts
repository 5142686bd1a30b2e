import { restJointNear, restPlace, type SkeletonContext } from './SkeletonContext.ts';
import type { ImagePoint } from '../ToolState.ts';

/**
 * Removes a joint (Delete on the selected joint, or a right click on it): a bend merges its two bones, an end
 * drops its twig; says in the status line what happened. Returns whether an edit was made.
 */
export function removeJoint(ctx: SkeletonContext, joint: number): boolean {
  const rig = ctx.rig();
  if (!rig || joint >= rig.skeleton.jointKinds.length) return false;
  const skipped = ctx.skeletonEdit({ type: 'removeJoint', at: restPlace(rig, joint) });
  ctx.notify(skipped ? `joint not removed: ${skipped}` : 'joint removed');
  if (!skipped) ctx.selectJoint(null);
  return !skipped;
}

/** Removes the joint under p (a right click), if there is one. */
export function removeJointAt(ctx: SkeletonContext, p: ImagePoint): boolean {
  const joint = restJointNear(ctx.rig(), p, ctx.grabRadius());
  return joint !== null && removeJoint(ctx, joint);
}

/** Makes `joint` the root as a skeleton edit (kept by position, so it survives another detail level). */
export function setRootEdit(ctx: SkeletonContext, joint: number): boolean {
  const rig = ctx.rig();
  if (!rig || joint >= rig.skeleton.jointKinds.length) return false;
  const skipped = ctx.skeletonEdit({ type: 'setRoot', at: restPlace(rig, joint) });
  ctx.notify(skipped ? `root not set: ${skipped}` : 'root set');
  return !skipped;
}
