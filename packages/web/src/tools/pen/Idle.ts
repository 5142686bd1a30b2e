import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { drawing } from './Drawing.ts';

/** Pen tool, waiting for a press to start an outline. */
export const penIdle: ToolState = {
  name: 'pen.idle',
  pointerDown(ctx: ToolContext, p: ImagePoint): ToolState {
    ctx.setHover(null);
    return drawing(ctx, [p.x, p.y]);
  },
};
