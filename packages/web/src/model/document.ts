import type { Command, Doc, Snapshot } from './types.ts';

/** An empty document: no picture, no rig, rest pose, default detail 0.5. */
export function emptyDoc(detail = 0.5): Doc {
  return { current: { picture: null, rig: null, pose: [], detail }, done: [], undone: [] };
}

/** Applies a command to a snapshot (pure). */
export function applyCommand(s: Snapshot, cmd: Command): Snapshot {
  switch (cmd.type) {
    case 'rotate':
    case 'ik':
    case 'arap':
    case 'setPose':
      return { ...s, pose: [...s.pose, cmd] };
    case 'animation':
      return { ...s, animation: cmd.after, pose: cmd.poseAfter };
    case 'resetPose':
      return { ...s, pose: [] };
    case 'setRoot':
      return { ...s, pose: [], rootJoint: cmd.after };
    case 'limits':
      return { ...s, limits: cmd.after };
    case 'pins':
      return { ...s, pins: cmd.after };
    case 'replace':
      return cmd.after;
  }
}

/** Reverts a command applied last to a snapshot (pure). */
export function revertCommand(s: Snapshot, cmd: Command): Snapshot {
  switch (cmd.type) {
    case 'rotate':
    case 'ik':
    case 'arap':
    case 'setPose':
      return { ...s, pose: s.pose.slice(0, -1) };
    case 'animation':
      return { ...s, animation: cmd.before, pose: cmd.poseBefore };
    case 'resetPose':
      return { ...s, pose: cmd.removed };
    case 'setRoot':
      return { ...s, pose: cmd.removed, rootJoint: cmd.before };
    case 'limits':
      return { ...s, limits: cmd.before };
    case 'pins':
      return { ...s, pins: cmd.before };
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

/** A command that hangs the hierarchy from `joint` (clearing the pose), or null when it already is the root. */
export function setRootCommand(s: Snapshot, joint: number | undefined, currentRoot: number): Command | null {
  if (joint === s.rootJoint || (joint !== undefined && joint === currentRoot && s.pose.length === 0)) return null;
  return { type: 'setRoot', before: s.rootJoint, after: joint, removed: s.pose };
}

/**
 * A command that sets bone `bone`'s limits to [min, max] radians (NaN: no bound), or null when nothing changes.
 * `boneCount` sizes a fresh limits array.
 */
export function setLimitCommand(s: Snapshot, bone: number, boneCount: number, min: number, max: number): Command | null {
  const before = s.limits;
  const after = before ? Float64Array.from(before) : new Float64Array(2 * boneCount).fill(NaN);
  after[2 * bone] = min;
  after[2 * bone + 1] = max;
  if (before && Object.is(before[2 * bone], min) && Object.is(before[2 * bone + 1], max)) return null;
  if (!before && Number.isNaN(min) && Number.isNaN(max)) return null;
  return { type: 'limits', before, after };
}

/** A command that adds a pin at vertex `v`, or removes it when it is pinned already. */
export function togglePinCommand(s: Snapshot, v: number): Command {
  const before = s.pins;
  const list = before ? Array.from(before) : [];
  const at = list.indexOf(v);
  if (at >= 0) list.splice(at, 1);
  else list.push(v);
  return { type: 'pins', before, after: Int32Array.from(list) };
}
