/** How a press and a change of tool reach the tools' state machines (each tool's idle state and the states it leads to). */
import { arapIdle } from '../tools/arap/Idle.ts';
import { cutIdle } from '../tools/cut/Idle.ts';
import { ikIdle } from '../tools/ik/Idle.ts';
import { penIdle } from '../tools/pen/Idle.ts';
import { attachAt } from '../tools/pieces/pieceActions.ts';
import { poseIdle } from '../tools/pose/Idle.ts';
import { skeletonIdle } from '../tools/skeleton/Idle.ts';
import type { ImagePoint, ToolState } from '../tools/ToolState.ts';
import type { Editor } from './Editor.ts';
import type { EditorToolContext } from './toolContext.ts';

/** The tools a user can hold. */
export type ToolName = 'pose' | 'ik' | 'arap' | 'pen' | 'skeleton' | 'cut';

const idleOf: Record<ToolName, ToolState> = { pose: poseIdle, ik: ikIdle, arap: arapIdle, pen: penIdle, skeleton: skeletonIdle, cut: cutIdle };

/** A press at p: stops playback, then hangs the piece "Attach to bone" waits with, or hands the press to the tool; the caller redraws. */
export function pressAt(editor: Editor, context: EditorToolContext, p: ImagePoint): void {
  editor.notice = '';
  if (editor.playing) editor.setPlaying(false);
  if (editor.attachFrom !== null) {
    attachAt(editor, p);
    return;
  }
  editor.state = editor.state.pointerDown?.(context, p) ?? editor.state;
}

/** Puts `tool` in hand at its idle state, abandoning the old tool's gesture and feedback; the caller redraws. */
export function switchTool(editor: Editor, context: EditorToolContext, tool: ToolName): void {
  editor.state.cancel?.(context);
  editor.tool = tool;
  editor.state = idleOf[tool];
  editor.hover = null;
  editor.hoverJoint = null;
  editor.arapHandle = null;
  editor.skeletonDraft = null;
  editor.preview = null;
  editor.draft = null;
  // The skeleton is edited at rest: a pose on screen would put the joints elsewhere than they are grabbed.
  if (tool === 'skeleton' && editor.current.pose.length > 0) {
    editor.resetPose();
    editor.notice = 'pose reset: the skeleton is edited at rest (undo brings the pose back)';
  }
}
