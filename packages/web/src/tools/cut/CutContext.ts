import type { ToolContext } from '../ToolState.ts';

/** What the Cut tool asks of the editor besides the common tool context. */
export interface CutContext extends ToolContext {
  /** Adds a finished cut stroke (`[x0, y0, ...]`, image pixels) and re-runs the pipeline with it (undoable). */
  submitCut(points: Float64Array): void;
}
