import { beforeEach, describe, expect, it } from 'vitest';
import { Editor } from '../src/editor/Editor.ts';
import { crossStroke, strokePipeline } from './helpers/strokePipeline.ts';
import { removeJoint, removeJointAt, setRootEdit } from '../src/tools/skeleton/skeletonActions.ts';
import { skeletonEditsOf, pipelineRigOf } from '../src/tools/skeleton/editedRig.ts';
import { checkSkeleton } from '../../core/src/check/checkSkeleton.ts';
import { JointKind } from '../../core/src/types.ts';
import { encodePng } from '../../core/src/export/encodePng.ts';
import { projectText, readProject } from '../src/project/projectFile.ts';

const flush = () => new Promise((r) => setTimeout(r, 0));

/** The cross (centre (300, 300), arms 150 long, 40 wide) drawn with the pen, then the Skeleton tool held. */
async function crossInSkeletonMode(): Promise<{ ed: Editor; clock: { t: number } }> {
  const ed = new Editor(strokePipeline());
  const clock = { t: 1000 };
  ed.clock = () => clock.t;
  await ed.openStroke(crossStroke());
  await flush();
  ed.setTool('skeleton');
  return { ed, clock };
}

const joints = (ed: Editor) => ed.current.rig!.skeleton.joints;
const jointCount = (ed: Editor) => ed.current.rig!.skeleton.jointKinds.length;
/** The joint nearest (x, y) in the document's skeleton. */
function nearest(ed: Editor, x: number, y: number): number {
  const j = joints(ed);
  let best = 0;
  for (let i = 1; i < j.length >> 1; i++) if (Math.hypot(j[2 * i] - x, j[2 * i + 1] - y) < Math.hypot(j[2 * best] - x, j[2 * best + 1] - y)) best = i;
  return best;
}
const at = (ed: Editor, j: number) => ({ x: joints(ed)[2 * j], y: joints(ed)[2 * j + 1] });

describe('the Skeleton tool, with simulated pointer input', () => {
  let ed: Editor;
  let clock: { t: number };
  beforeEach(async () => {
    ({ ed, clock } = await crossInSkeletonMode());
  });

  it('marks the joint under the pointer', () => {
    expect(ed.state.name).toBe('skeleton.idle');
    const tip = nearest(ed, 450, 300);
    ed.pointerMove({ x: at(ed, tip).x + 3, y: at(ed, tip).y });
    expect(ed.hoverJoint).toBe(tip);
    ed.pointerMove({ x: 300, y: 100 });
    expect(ed.hoverJoint).toBeNull();
  });

  it('dragging a joint moves it as one undoable edit; the bone follows in the pick; undo puts it back', () => {
    const tip = nearest(ed, 450, 300);
    const from = at(ed, tip);
    const original = joints(ed).slice();
    ed.pointerDown(from);
    expect(ed.state.name).toBe('skeleton.dragging');
    ed.pointerMove({ x: from.x - 10, y: from.y + 8 });
    expect(ed.skeletonDraft).toEqual({ joint: tip, x: from.x - 10, y: from.y + 8 });
    ed.pointerUp({ x: from.x - 20, y: from.y + 12 });
    expect(ed.state.name).toBe('skeleton.idle');
    expect(ed.skeletonDraft).toBeNull();
    expect(at(ed, tip)).toEqual({ x: from.x - 20, y: from.y + 12 });
    expect(skeletonEditsOf(ed.current.rig)).toEqual([{ type: 'moveJoint', at: [from.x, from.y], to: [from.x - 20, from.y + 12] }]);
    expect(checkSkeleton(ed.current.rig!.skeleton, { mesh: ed.current.rig!.mesh })).toEqual([]);
    // The pose tool picks the right arm with its tip at the moved joint.
    ed.setTool('pose');
    const part = ed.pickAt({ x: 400, y: 305 })!;
    expect(part.tipJoint).toBe(tip);
    ed.undo();
    expect(Array.from(joints(ed))).toEqual(Array.from(original));
    expect(skeletonEditsOf(ed.current.rig)).toEqual([]);
    ed.redo();
    expect(at(ed, tip)).toEqual({ x: from.x - 20, y: from.y + 12 });
  });

  it('dragging a joint out of the character changes nothing and says why', () => {
    const tip = nearest(ed, 450, 300);
    const from = at(ed, tip);
    const done = ed.doc.done.length;
    ed.pointerDown(from);
    ed.pointerMove({ x: from.x, y: from.y - 80 });
    ed.pointerUp({ x: from.x, y: from.y - 80 });
    expect(ed.doc.done).toHaveLength(done);
    expect(ed.notice).toMatch(/^joint not moved: .* outside the character/);
  });

  it('a press without a move selects the joint', () => {
    const tip = nearest(ed, 450, 300);
    ed.pointerDown(at(ed, tip));
    ed.pointerUp(at(ed, tip));
    expect(ed.selectedJoint).toBe(tip);
    expect(ed.doc.done).toHaveLength(1);
  });

  it('a double click on a bone adds a bend joint there; two slow clicks do not', () => {
    const n = jointCount(ed);
    ed.pointerDown({ x: 380, y: 302 });
    ed.pointerUp({ x: 380, y: 302 });
    clock.t += 900;
    ed.pointerDown({ x: 380, y: 302 });
    ed.pointerUp({ x: 380, y: 302 });
    expect(jointCount(ed)).toBe(n);
    clock.t += 150;
    ed.pointerDown({ x: 381, y: 302 });
    ed.pointerUp({ x: 381, y: 302 });
    expect(jointCount(ed)).toBe(n + 1);
    expect(ed.current.rig!.skeleton.jointKinds[n]).toBe(JointKind.bend);
    expect(Math.abs(at(ed, n).x - 381)).toBeLessThan(1);
    expect(ed.notice).toBe('joint added');
  });

  it('remove: an end joint drops its twig, a branch point stays; right click removes the joint under it; undo', () => {
    const n = jointCount(ed);
    const bones = ed.current.rig!.skeleton.bones.length >> 1;
    const centre = nearest(ed, 300, 300);
    expect(ed.skeletonAction((ctx) => removeJoint(ctx, centre))).toBe(false);
    expect(ed.notice).toMatch(/^joint not removed: joint \d+ is a branch point/);
    const top = nearest(ed, 300, 150);
    expect(ed.skeletonAction((ctx) => removeJointAt(ctx, { x: at(ed, top).x + 2, y: at(ed, top).y }))).toBe(true);
    expect(jointCount(ed)).toBe(n - 1);
    expect(ed.current.rig!.skeleton.bones.length >> 1).toBe(bones - 1);
    // The centre had four bones (or two branch points): the skeleton stays sound either way.
    expect(checkSkeleton(ed.current.rig!.skeleton, { mesh: ed.current.rig!.mesh })).toEqual([]);
    ed.undo();
    expect(jointCount(ed)).toBe(n);
  });

  it('set root is an edit: the hierarchy hangs from that joint', () => {
    const tip = nearest(ed, 300, 450);
    expect(ed.skeletonAction((ctx) => setRootEdit(ctx, tip))).toBe(true);
    expect(ed.current.rootJoint).toBe(tip);
    expect(ed.deformation()!.hierarchy.root).toBe(tip);
  });

  it('another detail replays the edits: the moved joint is still moved, and the status line counts them', async () => {
    const tip = nearest(ed, 450, 300);
    const from = at(ed, tip);
    ed.pointerDown(from);
    ed.pointerMove({ x: from.x - 20, y: from.y + 10 });
    ed.pointerUp({ x: from.x - 20, y: from.y + 10 });
    ed.pointerDown({ x: 300, y: 300 }); // on the centre joint: selects it, no edit
    ed.pointerUp({ x: 300, y: 300 });
    const pipelineBefore = pipelineRigOf(ed.current.rig!);
    await ed.setDetail(0.8);
    expect(pipelineRigOf(ed.current.rig!)).not.toBe(pipelineBefore);
    const moved = nearest(ed, from.x - 20, from.y + 10);
    expect(at(ed, moved)).toEqual({ x: from.x - 20, y: from.y + 10 });
    expect(ed.notice).toMatch(/1 of 1 skeleton edit\(s\) applied$/);
    ed.undo();
    expect(ed.current.detail).toBe(0.5);
  });
});

describe('the Skeleton tool and the pose', () => {
  it('taking the tool with a pose on shows the rest skeleton (the pose is reset, undoably)', async () => {
    const ed = new Editor(strokePipeline());
    await ed.openStroke(crossStroke());
    await flush();
    ed.pointerDown({ x: 420, y: 300 });
    ed.pointerMove({ x: 420, y: 340 });
    ed.pointerUp({ x: 420, y: 340 });
    expect(ed.current.pose).toHaveLength(1);
    ed.setTool('skeleton');
    expect(ed.current.pose).toHaveLength(0);
    expect(ed.notice).toMatch(/^pose reset/);
    ed.undo();
    expect(ed.current.pose).toHaveLength(1);
  });
});

describe('skeleton edits in the project file', () => {
  it('are saved by position and replayed when the project is opened again', async () => {
    const { ed } = await crossInSkeletonMode();
    const tip = nearest(ed, 450, 300);
    const from = at(ed, tip);
    ed.pointerDown(from);
    ed.pointerMove({ x: from.x - 20, y: from.y + 10 });
    ed.pointerUp({ x: from.x - 20, y: from.y + 10 });
    expect(ed.skeletonAction((ctx) => setRootEdit(ctx, tip))).toBe(true);
    const png = encodePng({ width: 2, height: 2, data: new Uint8ClampedArray(16).fill(255) });
    const back = readProject(projectText(ed.current, png, ed.folded(), null));
    expect(back.restore.skeletonEdits).toEqual(skeletonEditsOf(ed.current.rig));
    // Opening it rebuilds the rig and replays the edits on it (here: the same outline again).
    const picture = ed.current.picture!;
    const pipeline = strokePipeline();
    const reopened = new Editor({ ...pipeline, rigForPicture: () => pipeline.rigForStroke(picture.stroke!, picture.width, picture.height, 0.5) });
    await reopened.openPicture({ ...picture, kind: 'file' }, back.restore);
    expect(at(reopened, tip)).toEqual({ x: from.x - 20, y: from.y + 10 });
    expect(reopened.current.rootJoint).toBe(tip);
    expect(reopened.notice).toMatch(/2 of 2 skeleton edit\(s\) applied$/);
  });
});
