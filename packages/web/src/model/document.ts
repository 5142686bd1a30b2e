import type { Command, Doc, Snapshot } from './types.ts';

/** An empty document: no picture, no rig, rest pose, default detail 0.5. */
export function emptyDoc(detail = 0.5): Doc {
  return { current: { picture: null, rig: null, pose: [], detail }, done: [], undone: [] };
}

/** Applies a command to a snapshot (pure). */
export function applyCommand(s: Snapshot, cmd: Command): Snapshot {
  switch (cmd.type) {
    case 'rotate':
      return { ...s, pose: [...s.pose, cmd] };
    case 'resetPose':
      return { ...s, pose: [] };
    case 'replace':
      return cmd.after;
  }
}

/** Reverts a command applied last to a snapshot (pure). */
export function revertCommand(s: Snapshot, cmd: Command): Snapshot {
  switch (cmd.type) {
    case 'rotate':
      return { ...s, pose: s.pose.slice(0, -1) };
    case 'resetPose':
      return { ...s, pose: cmd.removed };
    case 'replace':
      return cmd.before;
  }
}

/** Executes a command: applies it and pushes it on the undo stack; clears the redo stack. */
export function execute(doc: Doc, cmd: Command): Doc {
  return { current: applyCommand(doc.current, cmd), done: [...doc.done, cmd], undone: [] };
}

/** Undoes the last command, or returns `doc` unchanged when there is none. */
export function undo(doc: Doc): Doc {
  const cmd = doc.done[doc.done.length - 1];
  if (!cmd) return doc;
  return { current: revertCommand(doc.current, cmd), done: doc.done.slice(0, -1), undone: [...doc.undone, cmd] };
}

/** Redoes the last undone command, or returns `doc` unchanged when there is none. */
export function redo(doc: Doc): Doc {
  const cmd = doc.undone[doc.undone.length - 1];
  if (!cmd) return doc;
  return { current: applyCommand(doc.current, cmd), done: [...doc.done, cmd], undone: doc.undone.slice(0, -1) };
}

/** A command that resets the pose, or null when the pose is already the rest pose. */
export function resetPoseCommand(s: Snapshot): Command | null {
  return s.pose.length === 0 ? null : { type: 'resetPose', removed: s.pose };
}
