// Version 2's pipeline switches (holes, inner lines, pieces, specks), piece attachments and changed part depths:
// round-tripped exactly, left out when not given, refused by path when damaged; version 0 and 1 files still open.
import { describe, expect, it } from 'vitest';
import { createProject } from '../../src/project/createProject.ts';
import { serializeProject } from '../../src/project/serializeProject.ts';
import { parseProject } from '../../src/project/parseProject.ts';
import { bytesToBase64 } from '../../src/project/bytesToBase64.ts';
import { encodePng } from '../../src/export/encodePng.ts';
import { projectRigOptions } from '../../src/project/projectRigOptions.ts';
import { HoneError } from '../../src/errors.ts';

const png = encodePng({ width: 3, height: 2, data: Uint8Array.from({ length: 24 }, (_, i) => (i * 53) % 256) });

function refused(value: unknown): string {
  try {
    parseProject(JSON.stringify(value));
  } catch (error) {
    expect(error).toBeInstanceOf(HoneError);
    expect((error as HoneError).code).toBe('NOT_A_PROJECT');
    return (error as HoneError).message;
  }
  throw new Error('not refused');
}

const full = () =>
  createProject({
    png, detail: 0.35, holes: true, innerLines: false, pieces: true, minPieceArea: 0.05,
    attachments: [{ piece: 1, target: 0, bone: 3, anchor: [120.25, 40.5] }, { piece: 2, target: 1, bone: 0, anchor: [10, 11] }],
    partLayers: [[10.5, 20.25, 2], [11, 21, -1], [12.125, 22, 0]],
    cuts: [[[0, 0], [2, 1]]],
  });

describe('project: switches, attachments and part depths', () => {
  it('round-trips every new field exactly, and a second save is byte-identical', () => {
    const project = full();
    expect(project.rig).toEqual({ detail: 0.35, bendJoints: true, root: null, holes: true, innerLines: false, pieces: true, minPieceArea: 0.05 });
    const text = serializeProject(project);
    const back = parseProject(text);
    expect(back).toEqual(project);
    expect(back.attachments).toEqual([{ piece: 1, target: 0, bone: 3, anchor: [120.25, 40.5] }, { piece: 2, target: 1, bone: 0, anchor: [10, 11] }]);
    expect(back.partLayers).toEqual([[10.5, 20.25, 2], [11, 21, -1], [12.125, 22, 0]]);
    expect(serializeProject(back)).toBe(text);
  });

  it('leaves out what was not given: no switches, no attachments, no depths', () => {
    const plain = createProject({ png, attachments: [], partLayers: [] });
    expect(Object.keys(plain.rig).sort()).toEqual(['bendJoints', 'detail', 'root']);
    expect(Object.keys(plain)).not.toContain('attachments');
    expect(Object.keys(plain)).not.toContain('partLayers');
    expect(parseProject(serializeProject(plain))).toEqual(plain);
    // false is a choice too, and is kept.
    expect(createProject({ png, holes: false, pieces: false }).rig).toMatchObject({ holes: false, pieces: false });
  });

  it('opens version 0 and version 1 files without the new fields', () => {
    const v0 = { hone: 'project', version: 0, image: `data:image/png;base64,${bytesToBase64(png)}`, settings: { detail: 0.6, bends: true }, timeline: null };
    const a = parseProject(JSON.stringify(v0));
    expect(a.rig).toEqual({ detail: 0.6, bendJoints: true, root: null });
    expect(a.attachments).toBeUndefined();
    const v1 = { format: 'hone-project', version: 1, picture: { mediaType: 'image/png', width: 3, height: 2, data: bytesToBase64(png) }, rig: { detail: 0.4, bendJoints: false, root: null }, skeletonEdits: [], poses: [], animation: null };
    const b = parseProject(JSON.stringify(v1));
    expect(b.version).toBe(2);
    expect(b.rig).toEqual(v1.rig);
    expect(b.partLayers).toBeUndefined();
  });

  it('refuses damaged values, naming the field', () => {
    const good = JSON.parse(serializeProject(full()));
    const damaged = (patch: (p: Record<string, any>) => void) => {
      const copy = structuredClone(good);
      patch(copy);
      return refused(copy);
    };
    expect(damaged((p) => (p.rig.holes = 'yes'))).toMatch(/damaged: rig\.holes/);
    expect(damaged((p) => (p.rig.innerLines = 1))).toMatch(/damaged: rig\.innerLines/);
    expect(damaged((p) => (p.rig.pieces = null))).toMatch(/damaged: rig\.pieces/);
    expect(damaged((p) => (p.rig.minPieceArea = 1.5))).toMatch(/damaged: rig\.minPieceArea/);
    expect(damaged((p) => (p.rig.minPieceArea = -0.1))).toMatch(/damaged: rig\.minPieceArea/);
    expect(damaged((p) => (p.attachments = {}))).toMatch(/damaged: attachments/);
    expect(damaged((p) => (p.attachments[0].piece = -1))).toMatch(/damaged: attachments\.0\.piece/);
    expect(damaged((p) => (p.attachments[1].bone = 0.5))).toMatch(/damaged: attachments\.1\.bone/);
    expect(damaged((p) => delete p.attachments[0].target)).toMatch(/damaged: attachments\.0\.target/);
    expect(damaged((p) => (p.attachments[0].anchor = [1]))).toMatch(/damaged: attachments\.0\.anchor/);
    expect(damaged((p) => (p.attachments[0].target = 1))).toMatch(/damaged: attachments\.0: a piece cannot hang on itself/);
    expect(damaged((p) => ((p.attachments[1].piece = 1), (p.attachments[1].target = 2)))).toMatch(/damaged: attachments: a piece is attached more than once/);
    expect(damaged((p) => (p.partLayers = [[1, 2]]))).toMatch(/damaged: partLayers\.0/);
    expect(damaged((p) => (p.partLayers[1][2] = 0.5))).toMatch(/damaged: partLayers\.1\.2/);
    expect(damaged((p) => (p.partLayers[2][0] = 'x'))).toMatch(/damaged: partLayers\.2\.0/);
  });
});

describe('projectRigOptions', () => {
  it('maps the rig settings and cuts onto RigOptions, absent switches at their defaults', () => {
    const options = projectRigOptions(full());
    expect(options).toMatchObject({ detail: 0.35, skeleton: { bendJoints: true }, holes: true, innerLines: false, pieces: true, minPieceArea: 0.05 });
    expect(options.cuts!.map((c) => Array.from(c))).toEqual([[0, 0, 2, 1]]);
    expect(projectRigOptions(full(), false).pieces).toBeUndefined();
    const plain = projectRigOptions(createProject({ png }));
    expect(plain).toEqual({ detail: 0.5, skeleton: { bendJoints: true }, holes: false, openContacts: false, innerLines: true });
    expect(projectRigOptions(createProject({ png, holes: true, openContacts: true })).openContacts).toBe(true);
  });
});
