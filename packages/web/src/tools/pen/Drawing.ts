import type { ImagePoint, ToolContext, ToolState } from '../ToolState.ts';
import { penIdle } from './Idle.ts';

/** Points closer than this (image pixels) to the last one are skipped: the pipeline resamples anyway. */
const minStep = 1;

/** Pen tool, drawing a closed outline; on release the outline goes to the pipeline. */
export function drawing(ctx: ToolContext, points: number[]): ToolState {
  ctx.setStroke(points);
  return {
    name: 'pen.drawing',
    pointerMove(c: ToolContext, p: ImagePoint): ToolState {
      const n = points.length;
      if (Math.hypot(p.x - points[n - 2], p.y - points[n - 1]) >= minStep) points.push(p.x, p.y);
      c.setStroke(points);
      return this;
    },
    pointerUp(c: ToolContext, p: ImagePoint): ToolState {
      this.pointerMove!(c, p);
      c.setStroke(null);
      c.submitStroke(Float64Array.from(points));
      return penIdle;
    },
    cancel(c: ToolContext): ToolState {
      c.setStroke(null);
      return penIdle;
    },
  };
}
