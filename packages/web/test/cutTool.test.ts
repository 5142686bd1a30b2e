// The Cut tool, headless: a stroke drawn with simulated pointer input slits the mesh, the arm becomes a part of its own.
import { beforeEach, describe, expect, it } from 'vitest';
import { Editor } from '../src/editor/Editor.ts';
import type { PipelineService } from '../src/editor/PipelineService.ts';
import type { RigData } from '../src/model/types.ts';
import { toEditorError } from '../src/editor/PipelineService.ts';
import { scaleRig } from '../src/worker/scaleRig.ts';
import { buildRig } from '../../core/src/pipeline/buildRig.ts';
import { armStroke, defaultArm, foldedArmDrawing, insideArm } from '../../core/test/cuts/foldedArmDrawing.ts';
import { triangleLayers } from '../src/tools/cut/triangleLayers.ts';
import { paintOrder } from '../src/render/paintOrder.ts';

const flush = () => new Promise((r) => setTimeout(r, 0));
const picture = foldedArmDrawing();

/** A pipeline that runs core in-process on the folded-arm drawing, inner lines off (the cut tool must do the work). */
function drawingPipeline(): PipelineService & { cuts: (readonly Float64Array[])[] } {
  const service = {
    cuts: [] as (readonly Float64Array[])[],
    rigForPicture(_id: number, detail: number, cuts?: readonly Float64Array[]): Promise<RigData> {
      service.cuts.push(cuts ?? []);
      try {
        return Promise.resolve(scaleRig(buildRig(picture, { detail, cuts: cuts ?? [], innerLines: false }), picture.width, picture.height, [240, 240, 240]));
      } catch (e) {
        return Promise.reject(toEditorError(e));
      }
    },
    rigForStroke(): Promise<RigData> {
      return Promise.reject({ code: 'INTERNAL', message: 'not used' });
    },
  };
  return service;
}

function centroid(rig: RigData, t: number): [number, number] {
  const v = rig.mesh.vertices;
  const [a, b, c] = rig.mesh.triangles.subarray(3 * t, 3 * t + 3);
  return [(v[2 * a] + v[2 * b] + v[2 * c]) / 3, (v[2 * a + 1] + v[2 * b + 1] + v[2 * c + 1]) / 3];
}

describe('the Cut tool', () => {
  let ed: Editor;
  let pipeline: ReturnType<typeof drawingPipeline>;
  beforeEach(async () => {
    pipeline = drawingPipeline();
    ed = new Editor(pipeline);
    await ed.openPicture({ id: 1, name: 'folded arm', width: picture.width, height: picture.height, kind: 'file' });
  });

  async function drawCut(points: Float64Array): Promise<void> {
    ed.setTool('cut');
    expect(ed.state.name).toBe('cut.idle');
    ed.pointerDown({ x: points[0], y: points[1] });
    expect(ed.state.name).toBe('cut.drawing');
    expect(ed.stroke).not.toBeNull();
    for (let i = 2; i < points.length; i += 2) ed.pointerMove({ x: points[i], y: points[i + 1] });
    ed.pointerUp({ x: points[points.length - 2], y: points[points.length - 1] });
    expect(ed.state.name).toBe('cut.idle');
    expect(ed.stroke).toBeNull();
    await flush();
  }

  it('a stroke along the arm re-runs the pipeline with it: one cut in the document and in the rig, one more limb end', async () => {
    const endsBefore = ed.current.rig!.skeleton.jointKinds.filter((k) => k === 0).length;
    await drawCut(armStroke());
    expect(pipeline.cuts).toHaveLength(2);
    expect(pipeline.cuts[1]).toHaveLength(1);
    expect(ed.current.cuts).toHaveLength(1);
    const rig = ed.current.rig!;
    expect(rig.cuts).toHaveLength(1);
    expect(rig.skeleton.jointKinds.filter((k) => k === 0).length).toBe(endsBefore + 1);
    const last = ed.doc.done.at(-1)!;
    expect(last.type === 'replace' && last.label).toBe('cut 1');
  });

  it('then hovering the forearm with the Pose tool highlights the arm only, pivot at the shoulder', async () => {
    await drawCut(armStroke());
    ed.setTool('pose');
    ed.pointerMove({ x: 125, y: 155 });
    expect(ed.state.name).toBe('pose.hovering');
    const rig = ed.current.rig!;
    const part = ed.hover!;
    expect(part.triangles.length).toBeGreaterThan(10);
    for (const t of part.triangles) expect(insideArm(...centroid(rig, t), defaultArm, 2)).toBe(true);
    const j = rig.skeleton.joints;
    expect(Math.hypot(j[2 * part.pivotJoint] - defaultArm.shoulder[0], j[2 * part.pivotJoint + 1] - defaultArm.shoulder[1])).toBeLessThan(30);
    expect(ed.lastPicked).toBe(part);
  });

  it('undo takes the cut back (rig and document); redo brings it again', async () => {
    await drawCut(armStroke());
    ed.undo();
    expect(ed.current.cuts ?? []).toHaveLength(0);
    expect(ed.current.rig!.cuts ?? []).toHaveLength(0);
    ed.redo();
    expect(ed.current.cuts).toHaveLength(1);
  });

  it('a slip (shorter than 8 px) is not a cut: no pipeline run, a note in the status line', async () => {
    await drawCut(Float64Array.of(100, 100, 103, 101));
    expect(pipeline.cuts).toHaveLength(1);
    expect(ed.current.cuts ?? []).toHaveLength(0);
    expect(ed.notice).toMatch(/too short/);
  });

  it('Escape while drawing abandons the stroke', async () => {
    ed.setTool('cut');
    ed.pointerDown({ x: 10, y: 10 });
    ed.pointerMove({ x: 100, y: 100 });
    ed.cancel();
    expect(ed.state.name).toBe('cut.idle');
    expect(ed.stroke).toBeNull();
    await flush();
    expect(pipeline.cuts).toHaveLength(1);
  });

  it('a detail change keeps the cuts', async () => {
    await drawCut(armStroke());
    await ed.setDetail(0.7);
    expect(pipeline.cuts.at(-1)).toHaveLength(1);
    expect(ed.current.cuts).toHaveLength(1);
    expect(ed.current.rig!.cuts).toHaveLength(1);
  });

  it('depth: the arm is in front by default; Send back puts the picked part below the body, Bring to front above', async () => {
    await drawCut(armStroke());
    const layers = ed.partLayers()!;
    const rig = ed.current.rig!;
    const front = [...layers.keys()].filter((t) => layers[t] === 1);
    expect(front.length).toBeGreaterThan(10);
    for (const t of front) expect(insideArm(...centroid(rig, t), defaultArm, 2)).toBe(true);
    expect(ed.movePartDepth(-1)).toBe(false); // nothing picked yet
    ed.setTool('pose');
    ed.pointerMove({ x: 125, y: 155 });
    expect(ed.movePartDepth(-1)).toBe(true);
    const back = ed.partLayers()!;
    for (const t of ed.lastPicked!.triangles) expect(back[t]).toBe(-1);
    // Painted in depth order, the part's triangles now come first.
    const order = paintOrder(triangleLayers(rig.mesh, back), rig.mesh.vertices, rig.mesh.vertices, rig.mesh.triangles);
    const first = new Set(order.subarray(0, ed.lastPicked!.triangles.length));
    for (const t of ed.lastPicked!.triangles) expect(first.has(t)).toBe(true);
    expect(ed.movePartDepth(1)).toBe(true);
    const raised = ed.partLayers()!;
    const inPart = new Set(ed.lastPicked!.triangles);
    const othersTop = Math.max(...[...raised.keys()].filter((t) => !inPart.has(t)).map((t) => raised[t]));
    for (const t of inPart) expect(raised[t]).toBe(othersTop + 1);
  });
});
