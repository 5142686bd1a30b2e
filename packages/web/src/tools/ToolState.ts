import type { PickedPart } from '../../../core/src/types.ts';
import type { Command, PoseEdit, RigData } from '../model/types.ts';
import type { Deformation } from '../model/deformation.ts';
import type { FoldedPose, PosedPoints } from '../model/posePoints.ts';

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
  /** The document's rig, or null. */
  rig(): RigData | null;
  /** The rig's deformation mesh, hierarchy and weights, or null. */
  deformation(): Deformation | null;
  /** The committed pose, folded, or null. */
  pose(): FoldedPose | null;
  /** What is shown now (committed pose plus the edit being dragged), or null. */
  shown(): PosedPoints | null;
  /** The document's joint limits (2 per bone, radians, NaN: none), if any. */
  limits(): Float64Array | undefined;
  /** The document's ARAP pins (deformation vertex ids). */
  pins(): Int32Array;
  /** Shows an IK or ARAP edit being dragged, not yet committed (null: none). */
  setDraft(edit: PoseEdit | null): void;
  /** Marks the joint under the pointer (null: none). */
  setHoverJoint(joint: number | null): void;
  /** Marks the vertex held in an ARAP drag (null: none). */
  setHandle(vertex: number | null): void;
  /** Selects a joint for the side panel (null: none). */
  selectJoint(joint: number | null): void;
  /** Adds a pin at a deformation vertex, or removes it there (undoable). */
  togglePin(vertex: number): void;
  /** How near (image pixels) the pointer must be to grab something. */
  grabRadius(): number;
  /** The posed joint nearest to p within the grab radius (with `movable`, only joints below the root), or null. */
  jointNear(p: ImagePoint, movable?: boolean): number | null;
  /** Tells the user something in the status line. */
  notify(message: string): void;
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
