import type { ToolContext, ToolState } from '../ToolState.ts';
import { strokeDrawing } from '../strokeDrawing.ts';
import type { CutContext } from './CutContext.ts';
import { cutIdle } from './Idle.ts';

/** A stroke shorter than this (image pixels) is a slip, not a cut. */
export const minCutLength = 8;

/**
 * Cut tool, drawing an open stroke over the picture (along the outline of an arm drawn over the body); on release
 * the stroke goes to the pipeline, which slits the mesh along it, so the part becomes a limb of its own.
 */
export function cutting(ctx: ToolContext, points: number[]): ToolState {
  return strokeDrawing(ctx, points, 'cut.drawing', (c) => {
    if (strokeLength(points) < minCutLength) {
      c.notify('Cut: too short; draw along the line where the part lies over the body.');
      return cutIdle;
    }
    (c as CutContext).submitCut(Float64Array.from(points));
    return cutIdle;
  }, cutIdle);
}

function strokeLength(points: readonly number[]): number {
  let sum = 0;
  for (let i = 2; i + 1 < points.length; i += 2) sum += Math.hypot(points[i] - points[i - 2], points[i + 1] - points[i - 1]);
  return sum;
}
