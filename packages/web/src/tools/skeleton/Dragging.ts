import type { ImagePoint, ToolState } from '../ToolState.ts';
import { restPlace, type SkeletonContext } from './SkeletonContext.ts';
import { skeletonIdle } from './Idle.ts';

/** A press and release closer than this (image pixels) is a click on the joint (select it), not a move. */
const minMove = 1;

/**
 * Skeleton tool, a joint held: it follows the pointer (a draft the overlay shows with its bones); on release
 * the move becomes an undoable `moveJoint` edit, or a click selects the joint.
 */
export function draggingJoint(ctx: SkeletonContext, joint: number, start: ImagePoint): ToolState {
  ctx.setHoverJoint(joint);
  return {
    name: 'skeleton.dragging',
    pointerMove(c: SkeletonContext, p: ImagePoint): ToolState {
      c.setSkeletonDraft({ joint, x: p.x, y: p.y });
      return this;
    },
    pointerUp(c: SkeletonContext, p: ImagePoint): ToolState {
      c.setSkeletonDraft(null);
      const rig = c.rig();
      if (!rig || Math.hypot(p.x - start.x, p.y - start.y) < minMove) {
        c.selectJoint(joint);
        return skeletonIdle;
      }
      const skipped = c.skeletonEdit({ type: 'moveJoint', at: restPlace(rig, joint), to: [p.x, p.y] });
      c.notify(skipped ? `joint not moved: ${skipped}` : 'joint moved');
      c.selectJoint(skipped ? joint : null);
      return skeletonIdle;
    },
    cancel(c: SkeletonContext): ToolState {
      c.setSkeletonDraft(null);
      return skeletonIdle;
    },
  };
}
