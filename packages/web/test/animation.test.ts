import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import 'fake-indexeddb/auto';
import { Editor } from '../src/editor/Editor.ts';
import { allKeyTimes, deleteKeys, emptyAnimation, figureKeyOf, setEasing, setKeys, snapTime } from '../src/model/keys.ts';
import { sampleAnimation } from '../../core/src/animate/sampleAnimation.ts';
import { projectText, readProject, looksLikeProject } from '../src/project/projectFile.ts';
import { clearWork, loadWork, saveWork } from '../src/project/autosave.ts';
import { encodePng } from '../../core/src/export/encodePng.ts';
import type { RotateCommand } from '../src/model/types.ts';
import { crossStroke, strokePipeline } from './helpers/strokePipeline.ts';

const angles = (...a: number[]) => Float64Array.from(a);

describe('timeline keys', () => {
  it('a key at a time reproduces the pose there; between two keys the angle is interpolated', () => {
    let a = emptyAnimation(3, [0, 0]);
    a = setKeys(a, 0, angles(0.5, 0, 0), undefined);
    expect(a.rotations.map((t) => t.bone)).toEqual([0]); // only the bone that moved
    a = setKeys(a, 1, angles(1.5, 0, -0.4), undefined);
    expect(a.rotations.map((t) => t.bone)).toEqual([0, 2]);
    expect(Array.from(sampleAnimation(a, 0).angles)).toEqual([0.5, 0, 0]);
    expect(sampleAnimation(a, 1).angles[0]).toBeCloseTo(1.5, 12);
    expect(sampleAnimation(a, 0.5).angles[0]).toBeCloseTo(1.0, 12);
    expect(allKeyTimes(a)).toEqual([0, 1]);
  });

  it('property: keying any pose at any frame makes sampleAnimation give that pose there', () => {
    fc.assert(fc.property(
      fc.array(fc.tuple(fc.integer({ min: 0, max: 48 }), fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 4, maxLength: 4 })), { minLength: 1, maxLength: 6 }),
      (keys) => {
        let a = emptyAnimation(4, [10, 20]);
        for (const [frame, pose] of keys) a = setKeys(a, snapTime(a, frame / 24), Float64Array.from(pose), undefined);
        const [frame, pose] = keys[keys.length - 1];
        const got = sampleAnimation(a, snapTime(a, frame / 24)).angles;
        pose.forEach((v, i) => expect(got[i]).toBeCloseTo(v, 8));
        for (const t of a.rotations) for (let i = 1; i < t.keys.length; i++) expect(t.keys[i].time).toBeGreaterThan(t.keys[i - 1].time);
      },
    ), { numRuns: 60 });
  });

  it('the figure affine round-trips through a figure key', () => {
    const pivot = [120, 300] as const;
    const a0 = 0.3, ox = 12, oy = -7;
    let a = emptyAnimation(1, pivot);
    const c = Math.cos(a0), s = Math.sin(a0);
    const root = Float64Array.from([c, s, -s, c, pivot[0] - (c * pivot[0] - s * pivot[1]) + ox, pivot[1] - (s * pivot[0] + c * pivot[1]) + oy]);
    const key = figureKeyOf(root, pivot, 0, 'linear');
    expect([key.angle, key.x, key.y].map((v) => +v.toFixed(9))).toEqual([a0, ox, oy]);
    a = setKeys(a, 0.5, angles(0), root);
    Array.from(sampleAnimation(a, 0.5).root).forEach((v, i) => expect(v).toBeCloseTo(root[i], 9));
  });

  it('easing and deletion act on the selected keys only', () => {
    let a = emptyAnimation(2, [0, 0]);
    a = setKeys(a, 0, angles(0, 1), undefined);
    a = setKeys(a, 1, angles(1, 0), undefined);
    const stepped = setEasing(a, { time: 0, bone: 0 }, 'step');
    expect(sampleAnimation(stepped, 0.5).angles[0]).toBe(0); // held
    expect(sampleAnimation(stepped, 0.5).angles[1]).toBeCloseTo(0.5, 12); // still linear
    const gone = deleteKeys(a, { time: 1, bone: null });
    expect(allKeyTimes(gone)).toEqual([0]);
    expect(deleteKeys(gone, { time: 0, bone: null }).rotations).toEqual([]);
  });
});

describe('the editor timeline', () => {
  async function editor() {
    const ed = new Editor(strokePipeline());
    await ed.openStroke(crossStroke());
    return ed;
  }
  const rotate = (ed: Editor, angle: number): RotateCommand => {
    const d = ed.deformation()!;
    const bone = 0;
    const pivotJoint = d.hierarchy.boneHead[bone];
    const cmd: RotateCommand = { type: 'rotate', bone, pivotJoint, tipJoint: d.hierarchy.boneTail[bone], region: new Uint32Array(0), angle };
    ed.commit(cmd);
    return cmd;
  };

  it('set key folds the pose edits into keys; scrubbing interpolates; undo brings the edits back', async () => {
    const ed = await editor();
    rotate(ed, 0.6);
    const a0 = ed.folded()!.angles[0];
    ed.setKey();
    expect(ed.current.pose).toEqual([]);
    expect(ed.folded()!.angles[0]).toBeCloseTo(a0, 12);
    ed.setTime(1);
    rotate(ed, 0.4);
    const a1 = ed.folded()!.angles[0];
    ed.setKey();
    ed.setTime(0.5);
    expect(ed.folded()!.angles[0]).toBeCloseTo((a0 + a1) / 2, 9);
    ed.undo();
    expect(ed.current.pose).toHaveLength(1);
    expect(ed.current.animation!.rotations[0].keys).toHaveLength(1);
  });

  it('a preset replaces the animation in one undoable step and says what it substituted', async () => {
    const ed = await editor();
    const done = ed.doc.done.length;
    const note = ed.applyMotion('walk');
    expect(ed.current.animation!.name).toBe('walk');
    expect(ed.doc.done.length).toBe(done + 1);
    expect(note).toMatch(/^walk applied/);
    ed.setTime(0.25);
    const mid = Array.from(ed.folded()!.angles);
    ed.setTime(0.5);
    expect(Array.from(ed.folded()!.angles)).not.toEqual(mid);
    ed.undo();
    expect(ed.current.animation).toBeUndefined();
  });

  it('a project round-trips the animation and unkeyed changes; foreign text is refused', async () => {
    const ed = await editor();
    ed.applyMotion('sway');
    ed.setTime(0.3);
    rotate(ed, 0.2);
    const d = ed.deformation()!;
    const png = encodePng({ width: 2, height: 2, data: new Uint8ClampedArray(16).fill(255) });
    const text = projectText(ed.current, png, ed.folded(), ed.animationPose(d));
    const back = readProject(text);
    expect(back.restore.animation).toEqual(JSON.parse(JSON.stringify(ed.current.animation)));
    const shown = ed.folded()!.angles;
    const base = ed.animationPose(d).angles;
    Array.from(back.restore.pose!.angles).forEach((v, i) => expect(v).toBeCloseTo(shown[i] - base[i], 12));
    expect(back.restore.pose!.relative).toBe(true);
    expect(() => readProject('{"hello": 1}')).toThrow(expect.objectContaining({ code: 'NOT_A_PROJECT' }));
    expect(() => readProject(text.slice(0, 100))).toThrow(expect.objectContaining({ code: 'NOT_A_PROJECT' }));
    expect(looksLikeProject('a.hone.json', new Uint8Array())).toBe(true);
    expect(looksLikeProject('a.png', new TextEncoder().encode('  {'))).toBe(true);
    expect(looksLikeProject('a.png', Uint8Array.of(0x89, 0x50))).toBe(false);
  });

  it('the autosave keeps the last work in IndexedDB until cleared', async () => {
    expect(await loadWork()).toBeNull();
    await saveWork({ text: 'one', name: 'a', savedAt: 1 });
    await saveWork({ text: 'two', name: 'b', savedAt: 2 });
    expect(await loadWork()).toEqual({ text: 'two', name: 'b', savedAt: 2 });
    await clearWork();
    expect(await loadWork()).toBeNull();
  });
});
