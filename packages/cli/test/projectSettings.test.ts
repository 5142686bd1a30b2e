// `hone project` keeps the holes / inner-lines / pieces switches, the attachments and the part depths through a round
// trip (flags change only what they name), and `hone export` of a project builds its rig with those settings.
import { describe, expect, it, beforeAll } from 'vitest';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { buildRig, parseProject, projectPicture } from '@hone/core';
import { kenneyPath } from '../../core/test/helpers/loadPicture.ts';
import { hone, temporaryFolder } from './cliHarness.ts';
import { writeBlobs } from './blobsPicture.ts';

const holed = kenneyPath('player_walk1'); // its arm closes a loop: one hole
let folder: string;
let blobs: string;

beforeAll(async () => {
  folder = temporaryFolder();
  blobs = await writeBlobs(folder);
});

const read = (path: string) => JSON.parse(readFileSync(path, 'utf8'));

describe('hone project: switches, attachments, part depths', () => {
  it('records the flags given; a re-save keeps every new field; a flag changes only what it names', async () => {
    const cuts = join(folder, 'cuts.json');
    writeFileSync(cuts, JSON.stringify([[[40, 100], [80, 100]]]));
    const made = join(folder, 'made.hone.json');
    const result = await hone('project', blobs, '--holes', '--pieces', '--min-piece-area', '0.05', '--no-inner-lines', '--cuts', cuts, '-o', made);
    expect(result.code, result.stderr).toBe(0);
    const project = read(made);
    expect(project.rig).toEqual({ detail: 0.5, bendJoints: true, root: null, holes: true, innerLines: false, pieces: true, minPieceArea: 0.05 });
    expect(project.cuts).toEqual([[[40, 100], [80, 100]]]);
    // Without flags nothing is recorded: the defaults hold.
    const plain = join(folder, 'plain.hone.json');
    expect((await hone('project', blobs, '-o', plain)).code).toBe(0);
    expect(read(plain).rig).toEqual({ detail: 0.5, bendJoints: true, root: null });

    project.attachments = [{ piece: 1, target: 0, bone: 2, anchor: [60.5, 80.25] }];
    project.partLayers = [[61, 90.5, 2], [62.25, 95, -1]];
    const edited = join(folder, 'edited.hone.json');
    writeFileSync(edited, JSON.stringify(project));
    const again = join(folder, 'again.hone.json');
    expect((await hone('project', edited, '-o', again)).code).toBe(0);
    expect(read(again)).toEqual(project);
    expect(parseProject(readFileSync(again, 'utf8'))).toEqual(project);

    const noHoles = join(folder, 'noholes.hone.json');
    expect((await hone('project', again, '--no-holes', '-o', noHoles)).code).toBe(0);
    expect(read(noHoles)).toEqual({ ...project, rig: { ...project.rig, holes: false } });
  });

  it('refuses a damaged switch naming the field, writing nothing', async () => {
    const made = join(folder, 'bad-source.hone.json');
    expect((await hone('project', blobs, '-o', made)).code).toBe(0);
    const project = read(made);
    project.rig.minPieceArea = 7;
    const bad = join(folder, 'bad.hone.json');
    writeFileSync(bad, JSON.stringify(project));
    const out = join(folder, 'never.hone.json');
    const result = await hone('project', bad, '-o', out);
    expect(result.code).not.toBe(0);
    expect(result.stderr).toMatch(/rig\.minPieceArea/);
    expect(() => readFileSync(out)).toThrow();
  });

  it('hone export of a project builds its rig with its Holes switch (the animation is made for that rig)', async () => {
    const made = join(folder, 'holed.hone.json');
    expect((await hone('project', holed, '--holes', '--motion', 'wave', '-o', made)).code).toBe(0);
    const project = parseProject(readFileSync(made, 'utf8'));
    const picture = projectPicture(project);
    // The project records no open-contacts switch, so it is rebuilt with the hole kept (as files before the switch).
    expect(project.rig.openContacts).toBeUndefined();
    const withHoles = buildRig(picture, { detail: project.rig.detail, holes: true, openContacts: false }).skeleton.bones.length / 2;
    const without = buildRig(picture, { detail: project.rig.detail, holes: false }).skeleton.bones.length / 2;
    expect(project.animation!.boneCount).toBe(withHoles);
    // Not the same skeleton, so an export that ignored the switch would refuse the animation.
    expect(withHoles).not.toBe(without);
    const out = join(folder, 'holed.png');
    const result = await hone('export', made, '--format', 'png-sequence', '--fps', '2', '--duration', '1', '-o', out);
    expect(result.code, result.stderr).toBe(0);
  });
});
