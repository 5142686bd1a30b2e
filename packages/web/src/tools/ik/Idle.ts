import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { dragging } from './Dragging.ts';

/** IK tool, waiting: the joint under the pointer (one below the root) is marked; a press grabs it. */
export const ikIdle: ToolState = {
  name: 'ik.idle',
  pointerMove(ctx: ToolContext, p: ImagePoint): ToolState {
    ctx.setHoverJoint(ctx.jointNear(p, true));
    return ikIdle;
  },
  pointerDown(ctx: ToolContext, p: ImagePoint): ToolState {
    const joint = ctx.jointNear(p, true);
    ctx.setHoverJoint(joint);
    if (joint === null) {
      ctx.selectJoint(ctx.jointNear(p));
      return ikIdle;
    }
    return dragging(ctx, joint, p) ?? ikIdle;
  },
  cancel(ctx: ToolContext): ToolState {
    ctx.setHoverJoint(null);
    return ikIdle;
  },
};
