// The project keeps what the new settings make: the Holes / Inner lines / Pieces / speck switches, the pieces'
// attachments and the depth order of parts; a reload (readProject + openPicture on a fresh editor and pipeline)
// restores them exactly, and the attached hat still follows the head. Skeleton edits on several pieces are refused
// in the status line, without an error.
import { describe, expect, it } from 'vitest';
import { Editor } from '../src/editor/Editor.ts';
import type { PipelineService } from '../src/editor/PipelineService.ts';
import { armAttach } from '../src/tools/pieces/pieceActions.ts';
import { projectText, readProject } from '../src/project/projectFile.ts';
import { piecesRefusal } from '../src/tools/skeleton/editedRig.ts';
import type { RigOptions } from '../../core/src/pipeline/buildRig.ts';
import { parseProject } from '../../core/src/project/parseProject.ts';
import { encodePng } from '../../core/src/export/encodePng.ts';
import { hatPicture as picture, hatPipeline, HAT, HEAD, largestMove, pieceVertices, turn } from './helpers/hatFigure.ts';

const png = encodePng(picture);
const ARM = { x: 165, y: 170 };

/** The worker's pipeline in-process, with the page's switches as fields (as `WorkerPipeline` has them). */
function switchesPipeline(): PipelineService & { holes: boolean; openContacts: boolean; innerLines: boolean; pieces: boolean; minPieceArea: number; asked: RigOptions[] } {
  const service = hatPipeline({ holes: false, openContacts: true, innerLines: true, pieces: false, minPieceArea: 0.02, asked: [] as RigOptions[] }, (detail, cuts) => {
    const options: RigOptions = {
      detail, holes: service.holes, openContacts: service.openContacts, innerLines: service.innerLines, cuts,
      ...(service.pieces ? { pieces: true, minPieceArea: service.minPieceArea } : {}),
    };
    service.asked.push(options);
    return options;
  });
  return service;
}

const info = { id: 1, name: 'hat', width: picture.width, height: picture.height, kind: 'file' as const };

/** An editor on the figure with Holes on, Inner lines off, Pieces on (specks under 3 %), the hat hung on the head, the right arm in front. */
async function madeWork() {
  const pipeline = switchesPipeline();
  Object.assign(pipeline, { holes: true, innerLines: false, pieces: true, minPieceArea: 0.03 });
  const ed = new Editor(pipeline);
  expect(await ed.openPicture(info)).toBe(true);
  ed.pointerMove(HAT);
  ed.pointerLeave();
  expect(armAttach(ed)).toBe(true);
  ed.pointerDown(HEAD);
  ed.pointerUp(HEAD);
  expect(ed.current.rig!.pieces!.links).toHaveLength(1);
  ed.pointerMove(ARM);
  ed.pointerLeave();
  expect(ed.movePartDepth(1)).toBe(true);
  return { ed, pipeline };
}

const save = (ed: Editor) => projectText(ed.current, png, ed.folded(), null, { settings: ed.pipelineSettings(), layers: ed.partLayers() });

describe('project: settings, attachments and depth in the editor', () => {
  it('saves the switches, the attachment (per-piece bone, anchor) and the changed depths', async () => {
    const { ed } = await madeWork();
    const project = parseProject(save(ed));
    expect(project.rig).toMatchObject({ holes: true, openContacts: true, innerLines: false, pieces: true, minPieceArea: 0.03 });
    const link = ed.current.rig!.pieces!.links[0];
    const starts = ed.current.rig!.pieces!.boneStarts;
    expect(project.attachments).toEqual([{ piece: 1, target: 0, bone: link.bone - starts[0], anchor: [link.x, link.y] }]);
    const layers = ed.partLayers()!;
    const front = layers.filter((l) => l === 1).length;
    expect(front).toBeGreaterThan(0);
    expect(project.partLayers).toHaveLength(front);
    expect(project.partLayers!.every(([, , l]) => l === 1)).toBe(true);
  });

  it('a reload restores the switches, the attachment and the depth exactly; the hat follows the head', async () => {
    const { ed } = await madeWork();
    const text = save(ed);
    const pipeline = switchesPipeline();
    const again = new Editor(pipeline);
    const read = readProject(text);
    expect(await again.openPicture({ ...info, id: 2 }, read.restore)).toBe(true);
    expect(again.lastError).toBeNull();
    expect({ holes: pipeline.holes, innerLines: pipeline.innerLines, pieces: pipeline.pieces, minPieceArea: pipeline.minPieceArea })
      .toEqual({ holes: true, innerLines: false, pieces: true, minPieceArea: 0.03 });
    expect(pipeline.asked[0]).toMatchObject({ holes: true, innerLines: false, pieces: true, minPieceArea: 0.03 });
    const a = ed.current.rig!, b = again.current.rig!;
    expect(b.pieces!.links).toEqual(a.pieces!.links);
    expect(Array.from(b.skeleton.bones)).toEqual(Array.from(a.skeleton.bones));
    expect(Array.from(again.partLayers()!)).toEqual(Array.from(ed.partLayers()!));
    // Saved again, the same text.
    expect(save(again)).toBe(text);
    // The hat turns with the head.
    const hat = pieceVertices(again, 1);
    turn(again, HEAD, 30);
    expect(largestMove(pieceVertices(again, 1), hat)).toBeGreaterThan(10);
  });

  it('a project without the switches opens with the defaults (and a damaged one changes nothing)', async () => {
    const pipeline = switchesPipeline();
    Object.assign(pipeline, { holes: true, pieces: true, innerLines: false });
    const ed = new Editor(pipeline);
    const plain = projectText({ picture: info, rig: null, pose: [], detail: 0.5 }, png, null, null);
    expect(await ed.openPicture(info, readProject(plain).restore)).toBe(true);
    expect({ holes: pipeline.holes, innerLines: pipeline.innerLines, pieces: pipeline.pieces }).toEqual({ holes: false, innerLines: true, pieces: false });
    // A file from before the open-contacts switch is rebuilt without it; a picture opened next gets it back.
    expect(pipeline.openContacts).toBe(false);
    expect(pipeline.asked.at(-1)).toMatchObject({ openContacts: false });
    expect(await ed.openPicture({ ...info, id: 3 })).toBe(true);
    expect(pipeline.openContacts).toBe(true);
    expect(pipeline.asked.at(-1)).toMatchObject({ openContacts: true });
    expect(ed.current.rig!.pieces).toBeUndefined();
    expect(() => readProject(plain.replace('"detail": 0.5', '"detail": 0.5, "pieces": "yes"'))).toThrow(/damaged: rig\.pieces/);
  });

  it('a re-run (Holes toggled) keeps the attachment and the depth order', async () => {
    const { ed, pipeline } = await madeWork();
    const links = ed.current.rig!.pieces!.links;
    const layers = ed.partLayers()!;
    pipeline.holes = false;
    expect(await ed.setDetail(ed.current.detail)).toBe(true);
    expect(ed.current.rig!.pieces!.links).toEqual(links);
    expect(Array.from(ed.partLayers()!)).toEqual(Array.from(layers));
  });

  it('skeleton edits on several pieces are refused in the status line, without an error; Pieces off, they apply', async () => {
    const pipeline = switchesPipeline();
    pipeline.pieces = true;
    const ed = new Editor(pipeline);
    await ed.openPicture(info);
    const rig = ed.current.rig!;
    const j = rig.skeleton.joints;
    const b = rig.skeleton.bones;
    const tip = b[1];
    const edit = { type: 'moveJoint' as const, at: [j[2 * tip], j[2 * tip + 1]] as [number, number], to: [j[2 * tip] + 2, j[2 * tip + 1] + 1] as [number, number] };
    expect(ed.skeletonEdit(edit)).toBe(piecesRefusal);
    expect(ed.current.rig).toBe(rig);
    expect(ed.lastError).toBeNull();
    expect(ed.deformation()).not.toBeNull();
    pipeline.pieces = false;
    await ed.setDetail(ed.current.detail);
    expect(ed.lastError).toBeNull();
    expect(ed.current.rig!.pieces).toBeUndefined();
    // The refused edit was not recorded, so it can be made now.
    expect(ed.skeletonEdit(edit)).toBeNull();
    expect(ed.current.rig!.skeleton.joints[2 * tip]).toBeCloseTo(edit.to[0], 6);
  });
});
