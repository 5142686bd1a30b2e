import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { cutting } from './Cutting.ts';

/** Cut tool, waiting for a press to start a cut stroke. */
export const cutIdle: ToolState = {
  name: 'cut.idle',
  pointerDown(ctx: ToolContext, p: ImagePoint): ToolState {
    ctx.setHover(null);
    return cutting(ctx, [p.x, p.y]);
  },
};
