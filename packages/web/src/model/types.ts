/**
 * The editor's document model: plain data that knows nothing of the screen.
 * All coordinates are the picture's full-resolution pixels (origin top-left, y down); angles in radians,
 * positive = clockwise on screen.
 */
import type { ClassifiedMesh, ChordalAxis, Contour, Skeleton } from '../../../core/src/types.ts';

/** The parts of a core `Rig` the editor keeps (the raw traced contours are left in the worker). */
export interface RigData {
  readonly width: number;
  readonly height: number;
  readonly source: 'alpha' | 'background' | 'ink' | 'stroke';
  readonly polygon: Contour;
  readonly mesh: ClassifiedMesh;
  readonly axis: ChordalAxis;
  readonly skeleton: Skeleton;
  /** Background colour found on the picture's border, RGB 0..255 (used to paint the paper under moved parts). */
  readonly background: readonly [number, number, number];
  /** Analysis size / full size (1 when the picture was analysed at full resolution). */
  readonly analysisScale: number;
}

/** Which picture the document is about; pixels live outside the model, keyed by `id`. */
export interface PictureInfo {
  readonly id: number;
  readonly name: string;
  readonly width: number;
  readonly height: number;
  readonly kind: 'sample' | 'file' | 'stroke';
  /** For a drawn outline: its points `[x0, y0, ...]` in drawing order (kept to re-run at another detail). */
  readonly stroke?: Float64Array;
}

/** One rotation of one part: the paper's step 5, held as data. */
export interface RotateCommand {
  readonly type: 'rotate';
  /** The bone that was picked. */
  readonly bone: number;
  /** The joint the part turns about. */
  readonly pivotJoint: number;
  /** The moving triangles (ids into `rig.mesh`), sorted ascending. */
  readonly region: Uint32Array;
  /** Angle in radians, positive = clockwise on screen. */
  readonly angle: number;
}

/** Everything the document holds at one moment. */
export interface Snapshot {
  readonly picture: PictureInfo | null;
  readonly rig: RigData | null;
  /** The pose: rotations applied in order to the rest mesh. */
  readonly pose: readonly RotateCommand[];
  /** Detail used to build `rig`, in [0, 1]. */
  readonly detail: number;
}

/** Clears the pose; remembers it so undo can bring it back. */
export interface ResetPoseCommand {
  readonly type: 'resetPose';
  readonly removed: readonly RotateCommand[];
}

/** Replaces picture and/or rig (open a picture, draw an outline, change the detail). */
export interface ReplaceCommand {
  readonly type: 'replace';
  readonly label: string;
  readonly before: Snapshot;
  readonly after: Snapshot;
}

/** Every change to the document: undoable, held as data. */
export type Command = RotateCommand | ResetPoseCommand | ReplaceCommand;

/** The document: current snapshot plus undo and redo stacks. */
export interface Doc {
  readonly current: Snapshot;
  /** Commands applied, oldest first. */
  readonly done: readonly Command[];
  /** Commands undone, the next to redo last. */
  readonly undone: readonly Command[];
}
