/**
 * "Attach to bone": with a piece picked (hovered or turned last), arm the action; the next click on a bone of
 * another piece hangs the piece on that bone, one undoable step (the rig is replaced by one with a link bone).
 */
import type { Editor } from '../../editor/Editor.ts';
import type { ImagePoint } from '../ToolState.ts';
import { attachedRig, pickPieceAt, pieceCount, pieceOfPick } from '../../model/pieces.ts';
import { toEditorError } from '../../editor/PipelineService.ts';

/** Arms "Attach to bone" for the piece last picked; false (with a notice) when there is nothing to attach. */
export function armAttach(editor: Editor): boolean {
  const rig = editor.current.rig;
  if (!rig?.pieces || pieceCount(rig) < 2) {
    editor.notice = 'Attach to bone needs several pieces: turn Pieces on';
    return false;
  }
  editor.attachFrom = pieceOfPick(editor.lastPicked);
  editor.notice = `click a bone of another piece to hang piece ${editor.attachFrom} on it (Esc: cancel)`;
  return true;
}

/** Hangs the armed piece on the bone a click at p picks, if it is another piece's; disarms. */
export function attachAt(editor: Editor, p: ImagePoint): boolean {
  const from = editor.attachFrom;
  editor.attachFrom = null;
  const s = editor.current;
  const rig = s.rig;
  const points = editor.posed();
  if (from === null || !rig?.pieces || !points) return false;
  const layout = rig.pieces;
  const part = pickPieceAt({ ...rig, pieces: layout }, points.vertices, points.joints, undefined, p.x, p.y);
  if (part.piece === from) {
    editor.notice = 'that is the piece itself: click a bone of another piece';
    return false;
  }
  const [x, y] = anchorOn(rig.skeleton.joints, rig.skeleton.bones, part.bone, pieceCentre(rig.skeleton.joints, layout.jointStarts, from));
  try {
    const after = attachedRig({ ...rig, pieces: layout }, from, part.bone, x, y);
    // Turns and IK drags name bones that keep their ids; whole poses and ARAP shapes are for the old bone count.
    const pose = s.pose.filter((edit) => edit.type === 'rotate' || edit.type === 'ik');
    editor.commit({ type: 'replace', label: 'attach piece', before: s, after: { ...s, rig: after, pose, animation: undefined } });
    editor.notice = `piece ${from} hangs on bone ${part.bone} of piece ${part.piece}`;
    return true;
  } catch (e) {
    editor.lastError = toEditorError(e);
    return false;
  }
}

/** The mean of a piece's rest joints, image pixels. */
function pieceCentre(joints: Float64Array, jointStarts: Uint32Array, piece: number): [number, number] {
  let x = 0, y = 0;
  const from = jointStarts[piece], to = jointStarts[piece + 1];
  for (let j = from; j < to; j++) (x += joints[2 * j]), (y += joints[2 * j + 1]);
  const n = Math.max(1, to - from);
  return [x / n, y / n];
}

/** The point of bone k (rest) nearest `c`. */
function anchorOn(joints: Float64Array, bones: Uint32Array, k: number, [cx, cy]: [number, number]): [number, number] {
  const ax = joints[2 * bones[2 * k]], ay = joints[2 * bones[2 * k] + 1];
  const ex = joints[2 * bones[2 * k + 1]] - ax, ey = joints[2 * bones[2 * k + 1] + 1] - ay;
  const ll = ex * ex + ey * ey;
  const s = ll > 0 ? Math.min(1, Math.max(0, ((cx - ax) * ex + (cy - ay) * ey) / ll)) : 0;
  return [ax + s * ex, ay + s * ey];
}
