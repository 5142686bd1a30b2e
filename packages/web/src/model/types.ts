/**
 * The editor's document model: plain data that knows nothing of the screen.
 * All coordinates are the picture's full-resolution pixels (origin top-left, y down); angles in radians,
 * positive = clockwise on screen.
 */
import type { ClassifiedMesh, ChordalAxis, Contour, Skeleton } from '../../../core/src/types.ts';
import type { Animation } from '../../../core/src/animate/Animation.ts';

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
  /** The cuts the pipeline made (the user's strokes and a drawing's inner lines), `[x0, y0, ...]` each; absent or empty: none. */
  readonly cuts?: readonly Float64Array[];
  /** With the Pieces setting and several pieces: where each merged piece's ids lie, and the attachments (see model/pieces.ts). */
  readonly pieces?: import('./pieces.ts').PieceLayout;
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

/** One rotation of one part: the paper's step 5, held as data (replayed as a turn of the picked bone, carrying its children). */
export interface RotateCommand {
  readonly type: 'rotate';
  /** The bone that was picked. */
  readonly bone: number;
  /** The joint the part turns about. */
  readonly pivotJoint: number;
  /** The bone's other joint (when absent: the other end of `bone`). */
  readonly tipJoint?: number;
  /** The picked triangles (ids into `rig.mesh`), sorted ascending: what the paper's rigid mode moves. */
  readonly region: Uint32Array;
  /** Angle in radians, positive = clockwise on screen. */
  readonly angle: number;
}

/** One inverse-kinematics drag: the chain's bones and their new local angles (radians, relative to the parent). */
export interface IKCommand {
  readonly type: 'ik';
  /** The joint that was dragged (a limb's end). */
  readonly endJoint: number;
  /** Bone ids of the chain, base first. */
  readonly bones: Uint32Array;
  /** The chain bones' local angles after the drag, one per entry of `bones`. */
  readonly angles: Float64Array;
  /** Where the end joint was dragged to, image pixels. */
  readonly target: readonly [number, number];
}

/**
 * One ARAP drag: the absolute shape of the deformation mesh after it, `[x0, y0, ...]` image pixels, one point per
 * deformation-mesh vertex. Later FK/IK edits compose with it: the shape is carried by the skinning as a
 * sculpted rest (see `foldPose`).
 */
export interface ArapCommand {
  readonly type: 'arap';
  readonly shape: Float64Array;
  /** The deformation-mesh vertex that was dragged (keyed as a pin with the document's pins by "Set key"). */
  readonly handle?: number;
}

/**
 * A whole pose, e.g. restored from a project: every bone's local angle (radians) and the figure's affine (6 numbers);
 * with `relative`, the angles are added to the pose below (unkeyed changes over an animation) and `root` is unused.
 */
export interface SetPoseCommand {
  readonly type: 'setPose';
  readonly angles: Float64Array;
  readonly root?: Float64Array;
  readonly relative?: boolean;
}

/** An edit of the pose, replayed in order over the rest pose (or over the animation's pose at the current time). */
export type PoseEdit = RotateCommand | IKCommand | ArapCommand | SetPoseCommand;

/** Everything the document holds at one moment. */
export interface Snapshot {
  readonly picture: PictureInfo | null;
  readonly rig: RigData | null;
  /** The pose: edits applied in order to the rest pose (forward kinematics over the bone hierarchy). */
  readonly pose: readonly PoseEdit[];
  /** Detail used to build `rig`, in [0, 1]. */
  readonly detail: number;
  /** The root joint of the bone hierarchy; absent: core's choice (the most central branch point). */
  readonly rootJoint?: number;
  /** Joint limits, 2 per bone `[min0, max0, ...]` in radians on the bone's local angle (NaN: none); absent: none. */
  readonly limits?: Float64Array;
  /** ARAP pins: deformation-mesh vertex ids; absent: none. */
  readonly pins?: Int32Array;
  /** Cut strokes (open polylines `[[x, y], ...]`, image pixels) from a project, kept so saving writes them back; absent: none. */
  readonly cuts?: readonly (readonly (readonly [number, number])[])[];
  /** The keyframe animation over the rig's bones (core's `Animation`, times in seconds); absent: none. */
  readonly animation?: Animation;
}

/**
 * Changes the animation (a key set or deleted, an easing, fps, duration, loop, a motion preset): the whole
 * animation and the pose edits are swapped, so undo is a swap back. Setting a key folds the unkeyed pose
 * edits into the keys, so they are cleared in `poseAfter`.
 */
export interface AnimationCommand {
  readonly type: 'animation';
  readonly label: string;
  readonly before: Animation | undefined;
  readonly after: Animation | undefined;
  readonly poseBefore: readonly PoseEdit[];
  readonly poseAfter: readonly PoseEdit[];
}

/** Clears the pose; remembers it so undo can bring it back. */
export interface ResetPoseCommand {
  readonly type: 'resetPose';
  readonly removed: readonly PoseEdit[];
}

/** Hangs the hierarchy from another joint; the pose (local angles of the old hierarchy) is cleared. */
export interface SetRootCommand {
  readonly type: 'setRoot';
  readonly before: number | undefined;
  readonly after: number | undefined;
  readonly removed: readonly PoseEdit[];
}

/** Sets the joint limits (the whole array, so undo is a swap). */
export interface SetLimitsCommand {
  readonly type: 'limits';
  readonly before: Float64Array | undefined;
  readonly after: Float64Array | undefined;
}

/** Sets the ARAP pins (the whole list). */
export interface SetPinsCommand {
  readonly type: 'pins';
  readonly before: Int32Array | undefined;
  readonly after: Int32Array | undefined;
}

/** Replaces picture and/or rig (open a picture, draw an outline, change the detail). */
export interface ReplaceCommand {
  readonly type: 'replace';
  readonly label: string;
  readonly before: Snapshot;
  readonly after: Snapshot;
}

/** Every change to the document: undoable, held as data. */
export type Command = PoseEdit | ResetPoseCommand | ReplaceCommand | SetRootCommand | SetLimitsCommand | SetPinsCommand | AnimationCommand;

/** The document: current snapshot plus undo and redo stacks. */
export interface Doc {
  readonly current: Snapshot;
  /** Commands applied, oldest first. */
  readonly done: readonly Command[];
  /** Commands undone, the next to redo last. */
  readonly undone: readonly Command[];
}
