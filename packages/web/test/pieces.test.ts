// Several pieces in the editor, headless: each piece gets a skeleton, any piece can be picked and turned, a hat
// attached to the head bone follows the head, and the attachment is undoable.
import { beforeEach, describe, expect, it } from 'vitest';
import { Editor } from '../src/editor/Editor.ts';
import type { PipelineService } from '../src/editor/PipelineService.ts';
import { pieceOfPick } from '../src/model/pieces.ts';
import { armAttach } from '../src/tools/pieces/pieceActions.ts';
import { hatPicture as picture, hatPipeline, HAT, HEAD, largestMove, pieceVertices, turn } from './helpers/hatFigure.ts';

const flush = () => new Promise((r) => setTimeout(r, 0));

/** The worker's pipeline in-process: Pieces on or off, as the page's setting. */
function piecesPipeline(): PipelineService & { pieces: boolean } {
  const state = { pieces: true };
  return hatPipeline(state, (detail) => ({ detail, pieces: state.pieces }));
}

describe('several pieces in the editor', () => {
  let ed: Editor;
  let pipeline: ReturnType<typeof piecesPipeline>;
  beforeEach(async () => {
    pipeline = piecesPipeline();
    ed = new Editor(pipeline);
    await ed.openPicture({ id: 1, name: 'hat', width: picture.width, height: picture.height, kind: 'file' });
  });

  it('Pieces on: one rig holding the body and the hat (the speck dropped), each with bones; off: the body only', async () => {
    const rig = ed.current.rig!;
    expect(rig.pieces!.jointStarts).toHaveLength(3);
    const bones = rig.pieces!.boneStarts;
    expect(bones[1]).toBeGreaterThan(0);
    expect(bones[2]).toBeGreaterThan(bones[1]);
    expect(ed.deformation()).not.toBeNull();
    // The default Jointed mode has a jointed skin over both pieces (seams bent by ARAP, not rigid parts).
    expect(ed.deformMode).toBe('jointed');
    const skin = ed.deformation()!.jointedSkin!;
    expect(skin).not.toBeNull();
    const piecesWithBands = new Set<number>();
    const d = ed.deformation()!;
    for (let v = 0; v < skin.bands.length; v++) if (skin.bands[v]) piecesWithBands.add(rig.pieces!.trianglePiece[d.mesh.cdtTriangle[v]]);
    expect([...piecesWithBands].sort()).toEqual([0, 1]);
    pipeline.pieces = false;
    await ed.setDetail(0.5);
    expect(ed.current.rig!.pieces).toBeUndefined();
    expect(ed.current.rig!.skeleton.bones.length / 2).toBe(bones[1]);
  });

  it('hovering the hat picks a part of the hat; turning it leaves the body where it was', () => {
    ed.pointerMove(HAT);
    expect(pieceOfPick(ed.hover)).toBe(1);
    const layout = ed.current.rig!.pieces!;
    for (const t of ed.hover!.triangles) expect(layout.trianglePiece[t]).toBe(1);
    const body = pieceVertices(ed, 0);
    const hat = pieceVertices(ed, 1);
    turn(ed, HAT, 40);
    expect(ed.current.pose).toHaveLength(1);
    expect(largestMove(pieceVertices(ed, 0), body)).toBe(0);
    expect(largestMove(pieceVertices(ed, 1), hat)).toBeGreaterThan(5);
  });

  it('unattached, the hat stays when the head turns; attached to the head bone, it follows the head rigidly; undo detaches', () => {
    const hat = pieceVertices(ed, 1);
    turn(ed, HEAD, 30);
    expect(largestMove(pieceVertices(ed, 1), hat)).toBe(0);
    ed.undo();
    // Pick the hat, arm "Attach to bone", click the head.
    ed.pointerMove(HAT);
    ed.pointerLeave();
    expect(armAttach(ed)).toBe(true);
    expect(ed.attachFrom).toBe(1);
    ed.pointerMove(HEAD);
    ed.pointerDown(HEAD);
    ed.pointerUp(HEAD);
    expect(ed.attachFrom).toBeNull();
    const rig = ed.current.rig!;
    expect(rig.pieces!.links).toHaveLength(1);
    expect(rig.pieces!.links[0].piece).toBe(1);
    expect(rig.skeleton.bones.length / 2).toBe(rig.pieces!.boneStarts[2] + 1);
    const last = ed.doc.done.at(-1)!;
    expect(last.type === 'replace' && last.label).toBe('attach piece');
    expect(ed.deformation()!.jointedSkin).not.toBeNull();
    // Turn the head: every hat vertex turns with it, about the head's pivot, by the head's angle.
    const headBefore = pieceVertices(ed, 0);
    turn(ed, HEAD, 30);
    const edit = ed.current.pose.at(-1)!;
    expect(edit.type).toBe('rotate');
    const moved = pieceVertices(ed, 1);
    expect(largestMove(moved, hat)).toBeGreaterThan(10);
    expect(largestMove(pieceVertices(ed, 0), headBefore)).toBeGreaterThan(10);
    const j = rig.skeleton.joints;
    const pivot = edit.type === 'rotate' ? edit.pivotJoint : -1;
    const angle = edit.type === 'rotate' ? edit.angle : 0;
    for (let i = 0; i < hat.length; i += 2) {
      const dx = hat[i] - j[2 * pivot], dy = hat[i + 1] - j[2 * pivot + 1];
      expect(moved[i]).toBeCloseTo(j[2 * pivot] + Math.cos(angle) * dx - Math.sin(angle) * dy, 6);
      expect(moved[i + 1]).toBeCloseTo(j[2 * pivot + 1] + Math.sin(angle) * dx + Math.cos(angle) * dy, 6);
    }
    // The hat's joints follow too (its root is posed by the link bone).
    const layout = rig.pieces!;
    const posedJoints = ed.posed()!.joints;
    for (let k = layout.jointStarts[1]; k < layout.jointStarts[2]; k++) {
      const dx = j[2 * k] - j[2 * pivot], dy = j[2 * k + 1] - j[2 * pivot + 1];
      expect(posedJoints[2 * k]).toBeCloseTo(j[2 * pivot] + Math.cos(angle) * dx - Math.sin(angle) * dy, 6);
    }
    // Smooth skinning carries the attached hat the same way.
    ed.setDeformMode('smooth');
    expect(largestMove(pieceVertices(ed, 1), moved)).toBeLessThan(1e-6);
    ed.setDeformMode('rigid');
    // Undo the turn, then the attachment: the hat hangs on nothing again.
    ed.undo();
    ed.undo();
    expect(ed.current.rig!.pieces!.links).toHaveLength(0);
    turn(ed, HEAD, 30);
    expect(largestMove(pieceVertices(ed, 1), hat)).toBe(0);
  });

  it('attaching the hat to itself is refused with a notice', () => {
    ed.pointerMove(HAT);
    armAttach(ed);
    ed.pointerDown(HAT);
    expect(ed.current.rig!.pieces!.links).toHaveLength(0);
    expect(ed.notice).toMatch(/piece itself/);
  });
});

describe('Pieces off', () => {
  it('the page without Pieces is as before: no layout, Attach refused', async () => {
    const pipeline = piecesPipeline();
    pipeline.pieces = false;
    const ed = new Editor(pipeline);
    await ed.openPicture({ id: 1, name: 'hat', width: picture.width, height: picture.height, kind: 'file' });
    await flush();
    expect(ed.current.rig!.pieces).toBeUndefined();
    expect(armAttach(ed)).toBe(false);
  });
});
