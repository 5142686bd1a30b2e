/**
 * The timeline's undoable edits: set, delete and ease keys, change the timing, apply a motion preset. Each
 * takes the editor, commits one step, and leaves the time, the selected key and the notice where the user
 * expects them.
 */
import { createMotion, type MotionName } from '../../../core/src/animate/createMotion.ts';
import type { Animation, Easing } from '../../../core/src/animate/Animation.ts';
import { deleteKeys, emptyAnimation, hasKey, lastTime, setEasing, setKeys, snapTime } from '../model/keys.ts';
import { keyedPoints, keyTargets } from '../model/animatedPose.ts';
import type { PoseEdit, RigData } from '../model/types.ts';
import type { Editor } from './Editor.ts';
import { weightsOf } from './poseViews.ts';

/** Commits a new animation (and pose edits) as one undoable step. */
export function changeAnimation(editor: Editor, label: string, after: Animation | undefined, poseAfter: readonly PoseEdit[] = editor.current.pose): void {
  const s = editor.current;
  editor.commit({ type: 'animation', label, before: s.animation, after, poseBefore: s.pose, poseAfter });
}

/** Keys the shown pose at the current time (snapped to a frame): the unkeyed pose edits become keys. */
export function keyShownPose(editor: Editor): void {
  const s = editor.current;
  const d = editor.deformation();
  const pose = editor.folded();
  if (!s.rig || !d || !pose) return;
  const boneCount = d.hierarchy.boneHead.length;
  let a = s.animation && s.animation.boneCount === boneCount ? s.animation : undefined;
  if (!a) a = emptyAnimation(boneCount, figurePivotOf(s.rig));
  const time = snapTime(a, editor.time);
  editor.time = time;
  editor.selectedKey = { time, bone: null };
  editor.notice = `key set at ${time.toFixed(2)} s`;
  // After moving the time: posed() reads editor.time, so these are the points at the snapped time.
  const shown = editor.posed();
  const before = a;
  const keyed = setKeys(a, time, pose.angles, pose.root);
  const rig = s.rig, weights = weightsOf(d, editor.deformMode);
  const withTargets = shown
    ? keyTargets(keyed, before, time, { rig, d, edits: s.pose, pins: s.pins, shown, poseAt: (t) => keyedPoints(rig, d, weights, before, t, s.limits) })
    : keyed;
  changeAnimation(editor, 'set key', withTargets, []);
}

/** Deletes the selected key(s), or those at the current time when none is selected. */
export function deleteSelectedKeys(editor: Editor): void {
  const a = editor.current.animation;
  const sel = editor.selectedKey ?? (a ? { time: snapTime(a, editor.time), bone: null } : null);
  if (!a || !sel || !hasKey(a, sel)) return;
  editor.selectedKey = null;
  editor.notice = `key deleted at ${sel.time.toFixed(2)} s`;
  changeAnimation(editor, 'delete key', deleteKeys(a, sel));
}

/** Sets the easing of the selected key(s). */
export function easeSelectedKeys(editor: Editor, easing: Easing): void {
  const a = editor.current.animation;
  const sel = editor.selectedKey;
  if (!a || !sel || !hasKey(a, sel)) return;
  changeAnimation(editor, 'easing', setEasing(a, sel, easing));
}

/** Sets frame rate, duration and looping (undoable); makes an empty animation when there is none yet. */
export function retime(editor: Editor, timing: { fps?: number; duration?: number; loop?: boolean }): void {
  const s = editor.current;
  const d = editor.deformation();
  if (!s.rig || !d) return;
  const a = s.animation ?? emptyAnimation(d.hierarchy.boneHead.length, figurePivotOf(s.rig));
  const fps = timing.fps !== undefined && timing.fps > 0 && timing.fps <= 120 ? timing.fps : a.fps;
  const duration = timing.duration !== undefined && timing.duration > 0 && timing.duration <= 600 ? timing.duration : a.duration;
  const loop = timing.loop ?? a.loop;
  if (s.animation && fps === a.fps && duration === a.duration && loop === a.loop) return;
  editor.time = Math.min(editor.time, lastTime({ fps, duration, loop }));
  changeAnimation(editor, 'timing', { ...a, fps, duration, loop });
}

/** Applies a motion preset to the character (replaces the animation; undoable); returns what it says. */
export function applyMotionPreset(editor: Editor, name: MotionName): string {
  const s = editor.current;
  const d = editor.deformation();
  if (!s.rig || !d) return '';
  const fps = s.animation?.fps ?? 24;
  const motion = createMotion(name, s.rig.skeleton, d.hierarchy, { fps });
  const notes = motion.substituted.map((x) => `${x.role}: ${x.instead}`);
  editor.notice = `${name} applied${notes.length ? ` — ${notes.join('; ')}` : ''}`;
  editor.time = 0;
  editor.selectedKey = null;
  changeAnimation(editor, `${name} preset`, motion.animation, []);
  return editor.notice;
}

/** Where the figure of a new animation turns: under the skeleton, at its horizontal middle (image pixels). */
function figurePivotOf(rig: RigData): [number, number] {
  const j = rig.skeleton.joints;
  let minX = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < j.length; i += 2) {
    minX = Math.min(minX, j[i]);
    maxX = Math.max(maxX, j[i]);
    maxY = Math.max(maxY, j[i + 1]);
  }
  return Number.isFinite(minX) ? [(minX + maxX) / 2, maxY] : [rig.width / 2, rig.height];
}
