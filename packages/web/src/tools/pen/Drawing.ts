import type { ToolContext, ToolState } from '../ToolState.ts';
import { strokeDrawing } from '../strokeDrawing.ts';
import { penIdle } from './Idle.ts';

/** Pen tool, drawing a closed outline; on release the outline goes to the pipeline. */
export function drawing(ctx: ToolContext, points: number[]): ToolState {
  return strokeDrawing(ctx, points, 'pen.drawing', (c) => {
    c.submitStroke(Float64Array.from(points));
    return penIdle;
  }, penIdle);
}
