import type { PickedPart } from '../../../../core/src/types.ts';
import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { poseIdle } from './Idle.ts';
import { rotating } from './Rotating.ts';

/** Pose tool, a part under the pointer: its region is highlighted and its pivot marked. */
export function hovering(part: PickedPart): ToolState {
  return {
    name: 'pose.hovering',
    pointerMove(ctx: ToolContext, p: ImagePoint): ToolState {
      const next = ctx.pickAt(p);
      ctx.setHover(next);
      return next ? hovering(next) : poseIdle;
    },
    pointerDown(ctx: ToolContext, p: ImagePoint): ToolState {
      // Pick again: the press may land a little away from the last move.
      const next = ctx.pickAt(p) ?? part;
      ctx.setHover(next);
      return rotating(ctx, next, p);
    },
    cancel(ctx: ToolContext): ToolState {
      ctx.setHover(null);
      return poseIdle;
    },
  };
}
