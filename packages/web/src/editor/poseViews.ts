/**
 * The poses the editor shows besides the committed one: the animation's pose at a time, a keyed pose for
 * the onion skin, and the committed pose with the drag in progress folded in.
 */
import type { PickedPart } from '../../../core/src/types.ts';
import { keyedPose } from '../model/animatedPose.ts';
import type { Deformation, DeformMode } from '../model/deformation.ts';
import { hasAnyKey } from '../model/keys.ts';
import { foldPose, posePoints, restPose, type FoldedPose, type PosedPoints } from '../model/posePoints.ts';
import type { PoseEdit } from '../model/types.ts';
import type { Editor } from './Editor.ts';

/** The skinning weights of `d` for a deformation mode (jointed: parts, posed by `posePoints`' seam solve; smooth: blended joints; rigid: the paper's regions). */
export function weightsOf(d: Deformation, mode: DeformMode): Deformation['rigid'] {
  return mode === 'smooth' ? d.smooth : mode === 'jointed' ? d.jointed : d.rigid;
}

/** What the pose edits apply to: the animation's pose at `time` (seconds) when it has keys, else the rest pose. */
export function animationPoseOf(editor: Editor, d: Deformation, time: number): FoldedPose {
  const a = editor.current.animation;
  if (!hasAnyKey(a) || a.boneCount !== d.hierarchy.boneHead.length) return restPose(d);
  // Keyed IK targets and ARAP pins are re-solved at every time (core's solveKeyedIK / sculptKeyedPins).
  return keyedPose(editor.current.rig!, d, weightsOf(d, editor.deformMode), a, time, editor.current.limits);
}

/** Points of the animation's pose at `time` with keyed IK targets and pins re-solved (the onion skin's ghosts). */
export function keyedPointsOf(editor: Editor, time: number): PosedPoints | null {
  const rig = editor.current.rig;
  const d = editor.deformation();
  if (!rig || !d) return null;
  return posePoints(rig, d, weightsOf(d, editor.deformMode), editor.animationPose(d, time));
}

/** Points of a pose given as local angles per bone and a figure affine (the onion skin's keyed poses). */
export function pointsOfPose(editor: Editor, pose: { angles: Float64Array; root?: Float64Array }): PosedPoints | null {
  const rig = editor.current.rig;
  const d = editor.deformation();
  if (!rig || !d || pose.angles.length !== d.hierarchy.boneHead.length) return null;
  return posePoints(rig, d, weightsOf(d, editor.deformMode), { angles: pose.angles, root: pose.root, rest: d.mesh.vertices });
}

/** What is shown: the committed pose plus the rotation or IK/ARAP edit being dragged. */
export function shownPoints(editor: Editor): PosedPoints | null {
  const base = editor.posed();
  const rig = editor.current.rig;
  const d = editor.deformation();
  if (!base || !rig || !d || (!editor.preview && !editor.draft)) return base;
  // An ARAP drag's frame is its solved shape (folding it into a sculpted rest and posing that gives the shape
  // back): showing it as is saves a sculpt and a skin solve per frame; the bones do not move.
  const draft = editor.draft;
  if (!editor.preview && draft?.type === 'arap' && draft.shape.length === d.mesh.vertices.length) {
    return { vertices: draft.shape.subarray(0, 2 * d.cdtVertexCount), joints: base.joints, deformed: draft.shape, root: base.root };
  }
  return posePoints(rig, d, weightsOf(d, editor.deformMode), editor.withDraft()!);
}

/** The committed pose with the edit in progress folded in (the committed pose when nothing is dragged). */
export function foldedWithDraft(editor: Editor): FoldedPose | null {
  const rig = editor.current.rig;
  const d = editor.deformation();
  const pose = editor.folded();
  if (!rig || !d || !pose) return null;
  const edit = editor.preview ? previewEdit(editor.preview) : editor.draft;
  return edit ? foldPose(rig, d, weightsOf(d, editor.deformMode), [edit], pose) : pose;
}

/** A rotation being dragged (the part and its angle, radians) as the pose edit it would commit. */
function previewEdit(preview: { part: PickedPart; angle: number }): PoseEdit {
  const { part, angle } = preview;
  return { type: 'rotate', bone: part.bone, pivotJoint: part.pivotJoint, tipJoint: part.tipJoint, region: part.triangles, angle };
}
