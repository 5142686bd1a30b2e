/** The tools' view of the editor: what the tools' state machines read from it and set on it. */
import { togglePinCommand } from '../model/document.ts';
import type { CutContext } from '../tools/cut/CutContext.ts';
import type { SkeletonContext } from '../tools/skeleton/SkeletonContext.ts';
import type { Editor } from './Editor.ts';

/** What every tool's states are called with (the Skeleton and Cut tools' contexts include all the others'). */
export type EditorToolContext = SkeletonContext & CutContext;

/** The context the tools' states are called with; every call reads or sets `editor` at that moment. */
export function toolContextOf(editor: Editor): EditorToolContext {
  return {
    skeletonEdit: (edit) => editor.skeletonEdit(edit),
    setSkeletonDraft: (draft) => {
      editor.skeletonDraft = draft;
    },
    now: () => editor.clock(),
    pickAt: (p) => editor.pickAt(p),
    jointAt: (j) => {
      const joints = editor.posed()!.joints;
      return { x: joints[2 * j], y: joints[2 * j + 1] };
    },
    setHover: (part) => {
      editor.hover = part;
    },
    setPreview: (preview) => {
      editor.preview = preview;
    },
    setStroke: (points) => {
      editor.stroke = points;
    },
    commit: (cmd) => editor.commit(cmd),
    submitStroke: (points) => {
      void editor.openStroke(points);
    },
    submitCut: (points: Float64Array) => {
      void editor.addCut(points);
    },
    rig: () => editor.current.rig,
    deformation: () => editor.deformation(),
    pose: () => editor.folded(),
    shown: () => editor.shown(),
    limits: () => editor.current.limits,
    pins: () => editor.current.pins ?? new Int32Array(0),
    setDraft: (edit) => {
      editor.draft = edit;
    },
    setHoverJoint: (j) => {
      editor.hoverJoint = j;
    },
    setHandle: (v) => {
      editor.arapHandle = v;
    },
    selectJoint: (j) => {
      editor.selectedJoint = j;
    },
    togglePin: (v) => editor.commit(togglePinCommand(editor.current, v)),
    grabRadius: () => editor.grabRadius,
    jointNear: (p, movable) => editor.jointNear(p, movable),
    notify: (message) => {
      editor.notice = message;
    },
  };
}
