import type { ImagePoint, ToolContext, ToolState } from './ToolState.ts';

/** Points closer than this (image pixels) to the last one are skipped: the pipeline resamples the stroke anyway. */
const minStep = 1;

/**
 * A tool state drawing a freehand stroke (image pixels, `[x0, y0, ...]` in `points`, grown in place) shown as
 * the editor's stroke; on release the stroke is handed to `finish`, on cancel it is dropped and `idle` follows.
 * Shared by the Pen (a closed outline) and the Cut tool (an open cut line).
 */
export function strokeDrawing(
  ctx: ToolContext,
  points: number[],
  name: string,
  finish: (c: ToolContext, points: number[]) => ToolState,
  idle: ToolState,
): ToolState {
  ctx.setStroke(points);
  return {
    name,
    pointerMove(c: ToolContext, p: ImagePoint): ToolState {
      const n = points.length;
      if (Math.hypot(p.x - points[n - 2], p.y - points[n - 1]) >= minStep) points.push(p.x, p.y);
      c.setStroke(points);
      return this;
    },
    pointerUp(c: ToolContext, p: ImagePoint): ToolState {
      this.pointerMove!(c, p);
      c.setStroke(null);
      return finish(c, points);
    },
    cancel(c: ToolContext): ToolState {
      c.setStroke(null);
      return idle;
    },
  };
}
