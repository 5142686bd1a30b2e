import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { emptyDoc, execute, redo, resetPoseCommand, undo } from '../src/model/document.ts';
import type { Command, Doc, RigData, RotateCommand, Snapshot } from '../src/model/types.ts';

const rot = (angle: number, bone = 0): RotateCommand => ({ type: 'rotate', bone, pivotJoint: 0, region: new Uint32Array([1, 2]), angle });
const fakeRig = (n: number) => ({ width: n } as unknown as RigData);
const replace = (before: Snapshot, n: number): Command => ({
  type: 'replace', label: `rig ${n}`, before,
  after: { picture: { id: n, name: `p${n}`, width: n, height: n, kind: 'file' }, rig: fakeRig(n), pose: [], detail: 0.5 },
});

describe('document model', () => {
  it('executes, undoes and redoes a rotation', () => {
    let doc = execute(emptyDoc(), rot(0.5));
    expect(doc.current.pose.map((c) => (c as RotateCommand).angle)).toEqual([0.5]);
    doc = undo(doc);
    expect(doc.current.pose).toEqual([]);
    expect(doc.undone).toHaveLength(1);
    doc = redo(doc);
    expect(doc.current.pose.map((c) => (c as RotateCommand).angle)).toEqual([0.5]);
  });

  it('undo and redo with empty stacks change nothing', () => {
    const doc = emptyDoc();
    expect(undo(doc)).toBe(doc);
    expect(redo(doc)).toBe(doc);
  });

  it('a new command clears the redo stack', () => {
    let doc = execute(execute(emptyDoc(), rot(1)), rot(2));
    doc = undo(doc);
    doc = execute(doc, rot(3));
    expect(doc.undone).toEqual([]);
    expect(doc.current.pose.map((c) => (c as RotateCommand).angle)).toEqual([1, 3]);
    expect(redo(doc)).toBe(doc);
  });

  it('reset pose is undoable and restores the same rotations', () => {
    let doc = execute(execute(emptyDoc(), rot(1)), rot(2, 3));
    const cmd = resetPoseCommand(doc.current)!;
    doc = execute(doc, cmd);
    expect(doc.current.pose).toEqual([]);
    expect(resetPoseCommand(doc.current)).toBeNull();
    doc = undo(doc);
    expect(doc.current.pose.map((c) => [(c as RotateCommand).angle, (c as RotateCommand).bone])).toEqual([[1, 0], [2, 3]]);
  });

  it('replacing the rig drops the pose and undo brings back rig and pose', () => {
    let doc = execute(emptyDoc(), replace(emptyDoc().current, 1));
    doc = execute(doc, rot(0.7));
    const posed = doc.current;
    doc = execute(doc, replace(doc.current, 2));
    expect(doc.current.rig).toEqual(fakeRig(2));
    expect(doc.current.pose).toEqual([]);
    doc = undo(doc);
    expect(doc.current).toBe(posed);
  });

  it('property: undoing everything returns the first snapshot; redoing as many returns the last', () => {
    type Op = { kind: 'rot'; angle: number } | { kind: 'reset' } | { kind: 'replace' } | { kind: 'undo' } | { kind: 'redo' };
    const op = fc.oneof(
      fc.record({ kind: fc.constant('rot' as const), angle: fc.double({ min: -3, max: 3, noNaN: true }) }),
      fc.constant({ kind: 'reset' as const }),
      fc.constant({ kind: 'replace' as const }),
      fc.constant({ kind: 'undo' as const }),
      fc.constant({ kind: 'redo' as const }),
    );
    fc.assert(
      fc.property(fc.array(op, { maxLength: 40 }), (ops: Op[]) => {
        let doc: Doc = emptyDoc();
        const first = doc.current;
        let n = 0;
        for (const o of ops) {
          if (o.kind === 'rot') doc = execute(doc, rot(o.angle));
          else if (o.kind === 'reset') {
            const c = resetPoseCommand(doc.current);
            if (c) doc = execute(doc, c);
          } else if (o.kind === 'replace') doc = execute(doc, replace(doc.current, ++n));
          else if (o.kind === 'undo') doc = undo(doc);
          else doc = redo(doc);
        }
        const last = doc.current;
        const steps = doc.done.length;
        const total = steps + doc.undone.length;
        while (doc.done.length) doc = undo(doc);
        expect(doc.current).toEqual(first);
        expect(doc.undone).toHaveLength(total);
        let back = doc;
        for (let i = 0; i < steps; i++) back = redo(back);
        expect(back.current).toEqual(last);
      }),
      { numRuns: 200 },
    );
  });
});
