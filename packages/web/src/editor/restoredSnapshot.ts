/** The snapshot a freshly built rig opens with when a project restores its root, animation, pose, limits, pins and cuts. */
import type { Animation } from '../../../core/src/animate/Animation.ts';
import type { SkeletonEdit } from '../../../core/src/edit/skeletonEditsSchema.ts';
import { deformationOf } from '../model/deformation.ts';
import type { PictureInfo, PoseEdit, RigData, Snapshot } from '../model/types.ts';
import type { PipelineSettings, SavedAttachment, SavedLayer } from '../project/projectExtras.ts';

/** What a project brings back besides its picture. */
export interface Restore {
  readonly detail: number;
  /** The project's skeleton edits, replayed on the rebuilt rig. */
  readonly skeletonEdits?: readonly SkeletonEdit[];
  readonly rootJoint?: number;
  readonly animation?: Animation;
  /** The still pose (local angle per bone and the figure's affine), or with `relative` unkeyed changes over the animation. */
  readonly pose?: { angles: Float64Array; root?: Float64Array; relative?: boolean };
  /** Joint limits, 2 per bone (radians, NaN: none). */
  readonly limits?: Float64Array;
  /** ARAP pins' rest positions `[x0, y0, ...]`, image pixels (each takes the nearest deformation vertex). */
  readonly pins?: Float64Array;
  /** Cut strokes, kept as they came (image pixels). */
  readonly cuts?: Snapshot['cuts'];
  /** The pipeline switches to build with (set on the pipeline before the rig is asked for). */
  readonly settings?: Partial<PipelineSettings>;
  /** Pieces to hang on bones of other pieces, after the rig is built. */
  readonly attachments?: readonly SavedAttachment[];
  /** Changed depths of cut parts, `[x, y, layer]` per triangle. */
  readonly partLayers?: readonly SavedLayer[];
}

/** The snapshot of a freshly built rig, with a project's root, animation and pose when they fit its skeleton. */
export function restoredSnapshot(picture: PictureInfo, rig: RigData, detail: number, restore: Restore | undefined, note: (s: string) => void): Snapshot {
  const base: Snapshot = { picture, rig, pose: [], detail };
  if (!restore) return base;
  const boneCount = rig.skeleton.bones.length >> 1;
  const joints = rig.skeleton.jointKinds.length;
  const rootJoint = restore.rootJoint !== undefined && restore.rootJoint < joints ? restore.rootJoint : undefined;
  const fits = (n: number) => n === boneCount;
  const animation = restore.animation && fits(restore.animation.boneCount) ? restore.animation : undefined;
  const pose: PoseEdit[] = restore.pose && fits(restore.pose.angles.length) ? [{ type: 'setPose', ...restore.pose }] : [];
  if ((restore.animation && !animation) || (restore.pose && pose.length === 0)) note(`the project's animation is for another skeleton (${restore.animation?.boneCount} bones, this one has ${boneCount}): left out`);
  return { ...base, rootJoint, animation, pose, ...restoredExtras(rig, rootJoint, restore) };
}

/** A project's joint limits (when they fit the skeleton), pins (on the nearest deformation vertices) and cuts. */
function restoredExtras(rig: RigData, rootJoint: number | undefined, restore: Restore): Pick<Snapshot, 'limits' | 'pins' | 'cuts'> {
  const out: { limits?: Float64Array; pins?: Int32Array; cuts?: Snapshot['cuts'] } = {};
  if (restore.limits && restore.limits.length === rig.skeleton.bones.length) out.limits = restore.limits;
  if (restore.cuts && restore.cuts.length > 0) out.cuts = restore.cuts;
  if (restore.pins && restore.pins.length >= 2) {
    try {
      out.pins = pinVertices(deformationOf(rig, rootJoint).mesh.vertices, restore.pins);
    } catch {
      // No deformation mesh, no pins: the editor says why when it next needs the mesh.
    }
  }
  return out;
}

/** The deformation vertex nearest each point `[x0, y0, ...]` (each vertex once). */
function pinVertices(vertices: Float64Array, points: Float64Array): Int32Array {
  const out: number[] = [];
  for (let i = 0; i + 1 < points.length; i += 2) {
    let best = -1, bestDistance = Infinity;
    for (let v = 0; v < vertices.length >> 1; v++) {
      const d = (vertices[2 * v] - points[i]) ** 2 + (vertices[2 * v + 1] - points[i + 1]) ** 2;
      if (d < bestDistance) (bestDistance = d), (best = v);
    }
    if (best >= 0 && !out.includes(best)) out.push(best);
  }
  return Int32Array.from(out);
}
