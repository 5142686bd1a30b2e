import type { ImagePoint, ToolState } from '../ToolState.ts';
import { doubleClickMs, restJointNear, type SkeletonContext } from './SkeletonContext.ts';
import { draggingJoint } from './Dragging.ts';

/** The last press that was not on a joint (a double click on a bone adds a joint there). */
interface Click {
  readonly x: number;
  readonly y: number;
  readonly time: number;
}

/** Skeleton tool, waiting: the joint under the pointer is marked; press on a joint to drag it, double-click a bone to add one. */
export function skeletonIdleAfter(last: Click | null): ToolState {
  return {
    name: 'skeleton.idle',
    pointerMove(ctx: SkeletonContext, p: ImagePoint): ToolState {
      ctx.setHoverJoint(restJointNear(ctx.rig(), p, ctx.grabRadius()));
      return this;
    },
    pointerDown(ctx: SkeletonContext, p: ImagePoint): ToolState {
      const joint = restJointNear(ctx.rig(), p, ctx.grabRadius());
      if (joint !== null) return draggingJoint(ctx, joint, p);
      const time = ctx.now();
      if (last && time - last.time <= doubleClickMs && Math.hypot(p.x - last.x, p.y - last.y) <= ctx.grabRadius()) {
        const skipped = ctx.skeletonEdit({ type: 'addJoint', at: [p.x, p.y] });
        ctx.notify(skipped ? `no joint added: ${skipped}` : 'joint added');
        return skeletonIdle;
      }
      ctx.selectJoint(null);
      return skeletonIdleAfter({ x: p.x, y: p.y, time });
    },
  };
}

/** Skeleton tool, waiting, no click before. */
export const skeletonIdle: ToolState = skeletonIdleAfter(null);
