import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { hovering } from './Hovering.ts';
import { rotating } from './Rotating.ts';

/** Pose tool, nothing under the pointer. */
export const poseIdle: ToolState = {
  name: 'pose.idle',
  pointerMove(ctx: ToolContext, p: ImagePoint): ToolState {
    const part = ctx.pickAt(p);
    if (!part) return poseIdle;
    ctx.setHover(part);
    return hovering(part);
  },
  pointerDown(ctx: ToolContext, p: ImagePoint): ToolState {
    const part = ctx.pickAt(p);
    if (!part) return poseIdle;
    ctx.setHover(part);
    return rotating(ctx, part, p);
  },
};
