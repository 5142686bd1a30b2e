/**
 * The keyframe model: plain data (JSON as it stands), so an editor's timeline, a project file and the
 * exporters share it. Times are seconds; angles radians, positive = clockwise on screen (y down); points
 * image pixels (origin top-left, y down).
 */

/**
 * How the value travels from a key to the NEXT key (the easing belongs to the segment a key starts):
 * `linear`; `ease-in` (slow start, cubic); `ease-out` (slow end); `ease-in-out` (smoothstep-like cubic);
 * `step` (hold this key's value until the next key).
 */
export type Easing = 'linear' | 'ease-in' | 'ease-out' | 'ease-in-out' | 'step';

/** The easings, in menu order. */
export const easings: readonly Easing[] = ['linear', 'ease-in', 'ease-out', 'ease-in-out', 'step'];

/** One key of a bone's rotation track. */
export interface AngleKey {
  /** Seconds from the start, ≥ 0. */
  readonly time: number;
  /** Local rotation of the bone relative to its parent, radians, positive = clockwise on screen; 0 = rest. */
  readonly angle: number;
  /** Easing of the way to the next key. */
  readonly easing: Easing;
}

/** One key of a 2D point track (an IK target, an ARAP pin's target, the figure's offset). */
export interface PointKey {
  readonly time: number;
  /** Image pixels (for the figure's offset: a displacement in pixels). */
  readonly x: number;
  readonly y: number;
  readonly easing: Easing;
}

/** One key of the whole figure's motion: a turn about the animation's `figurePivot`, then an offset. */
export interface FigureKey {
  readonly time: number;
  /** Offset in pixels (x right, y down). */
  readonly x: number;
  readonly y: number;
  /** Turn of the whole figure about `figurePivot`, radians, positive = clockwise on screen. */
  readonly angle: number;
  readonly easing: Easing;
}

/** The rotation keys of one bone (a bone id of the skeleton the animation was made for). */
export interface RotationTrack {
  readonly bone: number;
  /** Keys sorted by time (ascending, distinct times). */
  readonly keys: readonly AngleKey[];
}

/** The keys of one point target: `id` is the end joint for an IK target, the pin's index for an ARAP pin. */
export interface PointTrack {
  readonly id: number;
  readonly keys: readonly PointKey[];
  /**
   * An ARAP pin's rest position `[x, y]`, image pixels: the pin holds the mesh vertex nearest to it (so it finds
   * its vertex on any mesh of the character). Unused for an IK target; a pin track without it is not applied.
   */
  readonly anchor?: readonly [number, number];
}

/** An animation over the bones of one character. */
export interface Animation {
  /** A name for files and sprite-sheet animations, e.g. `wave`. */
  readonly name: string;
  /** Length in seconds (> 0). */
  readonly duration: number;
  /** Frames per second of playback and export (> 0). */
  readonly fps: number;
  /** True: plays again from the start after `duration` (time wraps); false: holds the last pose. */
  readonly loop: boolean;
  /** The number of bones of the skeleton it animates (a pose has one angle per bone). */
  readonly boneCount: number;
  /** Bone rotation tracks; a bone without a track stays at rest (angle 0). */
  readonly rotations: readonly RotationTrack[];
  /** The whole figure's turn and offset, sorted by time; empty = the figure stays in place. */
  readonly figure: readonly FigureKey[];
  /** The point the figure turns about, image pixels `[x, y]` (e.g. between the feet). */
  readonly figurePivot: readonly [number, number];
  /**
   * IK targets per limb end joint (`id`): each frame the limb's chain is re-solved (`solveKeyedIK`) from the
   * keyed rotations towards the target interpolated between keys. Applied by `poseAnimation`, not `posePuppet`.
   */
  readonly ikTargets: readonly PointTrack[];
  /**
   * ARAP pins (`id` = pin index, `anchor` = its rest position): each frame the mesh is re-solved with the pins
   * at their interpolated targets (`prepareKeyedPins`, `sculptKeyedPins`). Applied by `poseAnimation`.
   */
  readonly pins: readonly PointTrack[];
}

/** A sampled point target. */
export interface PointTarget {
  readonly id: number;
  readonly x: number;
  readonly y: number;
}

/**
 * A pose: what an animation gives at one time. Structurally a `SkeletonPose` (angles + root), so
 * `poseSkeleton(hierarchy, joints, pose)` takes it as it is.
 */
export interface Pose {
  /** Per bone, the local rotation in radians (positive = clockwise on screen), `boneCount` entries. */
  readonly angles: Float64Array;
  /** The whole figure's affine, 6 numbers in canvas `setTransform` layout (see `BoneTransforms`). */
  readonly root: Float64Array;
  /** IK targets at this time, image pixels. */
  readonly ikTargets: readonly PointTarget[];
  /** ARAP pin targets at this time, image pixels. */
  readonly pins: readonly PointTarget[];
}
