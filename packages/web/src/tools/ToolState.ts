import type { PickedPart } from '../../../core/src/types.ts';
import type { Command } from '../model/types.ts';

/** A point in the picture's pixels (origin top-left, y down). */
export interface ImagePoint {
  readonly x: number;
  readonly y: number;
}

/** What a tool may ask of the editor: read the document, pick, show feedback, commit commands. */
export interface ToolContext {
  /** The part a click at p would move (on the posed skeleton), or null when p is outside the character. */
  pickAt(p: ImagePoint): PickedPart | null;
  /** The pivot joint's place in the current pose. */
  jointAt(joint: number): ImagePoint;
  /** Shows (or hides, with null) the region a click would move. */
  setHover(part: PickedPart | null): void;
  /** Shows a rotation being dragged, not yet committed (null: none). */
  setPreview(preview: { part: PickedPart; angle: number } | null): void;
  /** Shows the outline being drawn (null: none). */
  setStroke(points: readonly number[] | null): void;
  /** Executes an undoable command. */
  commit(cmd: Command): void;
  /** Hands a finished outline to the pipeline. */
  submitStroke(points: Float64Array): void;
}

/** One state of a tool's state machine; each handler returns the next state (often itself). */
export interface ToolState {
  readonly name: string;
  pointerDown?(ctx: ToolContext, p: ImagePoint): ToolState;
  pointerMove?(ctx: ToolContext, p: ImagePoint): ToolState;
  pointerUp?(ctx: ToolContext, p: ImagePoint): ToolState;
  /** Escape or the pointer lost: abandon what is in progress. */
  cancel?(ctx: ToolContext): ToolState;
}
