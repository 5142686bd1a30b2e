/**
 * The editor's document as a Hone project file and back: core's createProject / parseProject do the format
 * (versioned, zod-checked, migrated); this maps it onto the editor's snapshot.
 */
import { createProject } from '../../../core/src/project/createProject.ts';
import { parseProject } from '../../../core/src/project/parseProject.ts';
import { serializeProject } from '../../../core/src/project/serializeProject.ts';
import { base64ToBytes } from '../../../core/src/project/base64ToBytes.ts';
import type { Project } from '../../../core/src/project/projectSchema.ts';
import type { Animation } from '../../../core/src/animate/Animation.ts';
import type { Restore } from '../editor/Editor.ts';
import type { FoldedPose } from '../model/posePoints.ts';
import type { Snapshot } from '../model/types.ts';
import { hasAnyKey } from '../model/keys.ts';
import { deformationOf } from '../model/deformation.ts';
import { skeletonEditsOf } from '../tools/skeleton/editedRig.ts';
import { attachmentsOf, changedLayers, settingsOfProject, type PipelineSettings } from './projectExtras.ts';

/** Name of the saved pose that holds unkeyed changes over an animation (angles added to the animation's). */
export const unkeyedPoseName = 'unkeyed changes';

/** What a project keeps from outside the snapshot: the pipeline's switches and the cut parts' depth (`Editor.partLayers`). */
export interface ProjectExtras {
  readonly settings?: Partial<PipelineSettings>;
  readonly layers?: Int32Array | null;
}

/**
 * The project text of a snapshot: its picture (PNG bytes), detail, root, animation, pose, skeleton edits, joint
 * limits, ARAP pins (as rest positions), cut strokes, the pieces' attachments and, from `extras`, the pipeline
 * switches (Holes, Inner lines, Pieces, specks) and the changed depths of cut parts.
 * @param shown The pose shown now (folded), and `base` the animation's pose under it (null: no animation).
 * @throws HoneError NOT_A_PICTURE when `png` is not a PNG.
 */
export function projectText(s: Snapshot, png: Uint8Array, shown: FoldedPose | null, base: FoldedPose | null, extras: ProjectExtras = {}): string {
  const poses: Project['poses'] = [];
  if (shown && s.pose.length > 0) {
    poses.push({ name: 'current', angles: [...shown.angles], root: [...(shown.root ?? [1, 0, 0, 1, 0, 0])] });
    if (base && hasAnyKey(s.animation)) {
      poses.push({ name: unkeyedPoseName, angles: Array.from(shown.angles, (a, i) => a - base.angles[i]), root: [1, 0, 0, 1, 0, 0] });
    }
  }
  const project = createProject({
    png, detail: s.detail, root: s.rootJoint ?? null, animation: s.animation ?? null, poses, skeletonEdits: [...skeletonEditsOf(s.rig)],
    limits: s.limits, pins: pinPoints(s), cuts: s.cuts,
    ...extras.settings, attachments: attachmentsOf(s.rig), partLayers: s.rig ? changedLayers(s.rig, extras.layers) : [],
  });
  return serializeProject(project);
}

/** The document's pins as rest positions `[x0, y0, ...]` (they are deformation-vertex ids, which another mesh density renumbers). */
function pinPoints(s: Snapshot): Float64Array | undefined {
  if (!s.rig || !s.pins || s.pins.length === 0) return undefined;
  let rest: Float64Array;
  try {
    rest = deformationOf(s.rig, s.rootJoint).mesh.vertices;
  } catch {
    return undefined;
  }
  return Float64Array.from(Array.from(s.pins).flatMap((v) => [rest[2 * v], rest[2 * v + 1]]));
}

/** A project read from text: its PNG bytes and what to restore. Throws HoneError NOT_A_PROJECT (core's words). */
export function readProject(text: string): { png: Uint8Array; width: number; height: number; restore: Restore } {
  const project = parseProject(text);
  const png = base64ToBytes(project.picture.data);
  const animation = (project.animation ?? undefined) as Animation | undefined;
  const unkeyed = project.poses.find((p) => p.name === unkeyedPoseName);
  const current = project.poses.find((p) => p.name === 'current') ?? project.poses[0];
  const pose = hasAnyKey(animation)
    ? unkeyed && { angles: Float64Array.from(unkeyed.angles), relative: true }
    : current && { angles: Float64Array.from(current.angles), root: Float64Array.from(current.root) };
  return {
    png,
    width: project.picture.width,
    height: project.picture.height,
    restore: {
      detail: project.rig.detail, rootJoint: project.rig.root ?? undefined, animation, pose: pose || undefined, skeletonEdits: project.skeletonEdits,
      ...(project.limits ? { limits: Float64Array.from(project.limits.flatMap(([lo, hi]) => [lo ?? NaN, hi ?? NaN])) } : {}),
      ...(project.pins ? { pins: Float64Array.from(project.pins.flat()) } : {}),
      ...(project.cuts ? { cuts: project.cuts } : {}),
      settings: settingsOfProject(project.rig),
      ...(project.attachments ? { attachments: project.attachments } : {}),
      ...(project.partLayers ? { partLayers: project.partLayers } : {}),
    },
  };
}

/** Whether a file looks like a project rather than a picture: named .json, or text starting with `{`. */
export function looksLikeProject(name: string, head: Uint8Array): boolean {
  if (/\.json$/i.test(name)) return true;
  let i = 0;
  while (i < head.length && head[i] <= 0x20) i++;
  return head[i] === 0x7b;
}
