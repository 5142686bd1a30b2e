import { beforeAll, describe, expect, it } from 'vitest';
import { spawn } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import sharp from 'sharp';
import UPNG from 'upng-js';
import { hone, temporaryFolder } from './cliHarness.ts';

const sprite = resolve(import.meta.dirname, '../../../../shared/data/kenney/player_walk1.png');
let folder: string;

beforeAll(() => {
  folder = temporaryFolder();
});

describe('hone export', () => {
  it('writes an animated GIF of the size asked for', async () => {
    const out = join(folder, 'walk.gif');
    const result = await hone('export', sprite, '--format', 'gif', '--motion', 'walk', '--size', '64x80', '--fps', '12', '-o', out);
    expect(result.code, result.stderr).toBe(0);
    const meta = await sharp(out, { animated: true }).metadata();
    expect(meta).toMatchObject({ format: 'gif', pages: 12, width: 64, pageHeight: 80 });
  });

  it('--deformation jointed: writes a GIF; refused for glTF (a skin holds weights, not seams), nothing written', async () => {
    const gif = join(folder, 'jointed.gif');
    const result = await hone('export', sprite, '--format', 'gif', '--motion', 'walk', '--size', '64x80', '--fps', '12', '--deformation', 'jointed', '-o', gif);
    expect(result.code, result.stderr).toBe(0);
    expect(result.stderr).toBe('');
    expect((await sharp(gif, { animated: true }).metadata()).pages).toBe(12);
    const glb = join(folder, 'jointed.glb');
    const refused = await hone('export', sprite, '--format', 'gltf', '--deformation', 'jointed', '-o', glb);
    expect(refused.code).toBe(1);
    expect(refused.stderr).toMatch(/^hone export: .*glTF skin.*\n$/);
    expect(existsSync(glb)).toBe(false);
  });

  it('writes a sprite sheet and its atlas beside it, and a numbered PNG sequence', async () => {
    const sheet = join(folder, 'sheet.png');
    expect((await hone('export', sprite, '--format', 'spritesheet', '--motion', 'jump', '--fps', '5', '--size', '40x50', '-o', sheet)).code).toBe(0);
    const atlas = JSON.parse(readFileSync(join(folder, 'sheet.json'), 'utf8'));
    expect(atlas.meta.image).toBe('sheet.png');
    expect(atlas.animations.jump).toHaveLength(7); // a one-shot 1.2 s at 5 fps: 6 intervals, 7 frames
    expect(Object.keys(atlas.frames)).toHaveLength(7);
    const seq = join(folder, 'seq', 'sway.png');
    await import('node:fs/promises').then((fs) => fs.mkdir(join(folder, 'seq')));
    expect((await hone('export', sprite, '--format', 'png-sequence', '--motion', 'sway', '--fps', '2', '--background', '#203040', '-o', seq)).code).toBe(0);
    expect(readdirSync(join(folder, 'seq')).sort()).toEqual(['sway-0001.png', 'sway-0002.png', 'sway-0003.png', 'sway-0004.png']);
    const { data } = await sharp(join(folder, 'seq', 'sway-0001.png')).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
    expect(Array.from(data.subarray(0, 4))).toEqual([0x20, 0x30, 0x40, 255]);
  });

  it('makes a project and exports it (its animation, --fps overriding), APNG keeping alpha', async () => {
    const project = join(folder, 'char.hone.json');
    expect((await hone('project', sprite, '--motion', 'sway', '-o', project)).code).toBe(0);
    expect(JSON.parse(readFileSync(project, 'utf8'))).toMatchObject({ format: 'hone-project', version: 2, animation: { name: 'sway' } });
    const out = join(folder, 'sway.png');
    const result = await hone('export', project, '--format', 'apng', '--fps', '4', '-o', out);
    expect(result.code, result.stderr).toBe(0);
    const decoded = UPNG.decode(new Uint8Array(readFileSync(out)));
    expect(decoded.frames).toHaveLength(8);
    const first = new Uint8Array(UPNG.toRGBA8(decoded)[0]);
    const alphas = new Set<number>();
    for (let i = 3; i < first.length; i += 4) alphas.add(first[i]);
    expect(alphas.has(0) && alphas.has(255) && alphas.size > 3).toBe(true);
  });

  it('hone project re-saves a project keeping every field (limits, pins, cuts, skeleton edits, keyed IK and pins)', async () => {
    const made = join(folder, 'full.hone.json');
    expect((await hone('project', sprite, '--motion', 'wave', '-o', made)).code).toBe(0);
    const project = JSON.parse(readFileSync(made, 'utf8'));
    const bones = project.animation.boneCount;
    project.limits = Array.from({ length: bones }, (_, k) => (k === 0 ? [-0.5, null] : [null, null]));
    project.pins = [[10, 20], [30.5, 40]];
    project.cuts = [[[1, 2], [3, 4], [5, 6]]];
    project.skeletonEdits = [{ type: 'moveJoint', at: [10, 10], to: [12, 11] }];
    project.poses = [{ name: 'current', angles: Array(bones).fill(0.1), root: [1, 0, 0, 1, 2, 3] }];
    project.animation.ikTargets = [{ id: 1, keys: [{ time: 0, x: 20, y: 30, easing: 'linear' }] }];
    project.animation.pins = [{ id: 0, anchor: [10, 20], keys: [{ time: 0, x: 11, y: 21, easing: 'step' }] }];
    const edited = join(folder, 'edited.hone.json');
    writeFileSync(edited, JSON.stringify(project));
    const again = join(folder, 'again.hone.json');
    const result = await hone('project', edited, '-o', again);
    expect(result.code, result.stderr).toBe(0);
    expect(JSON.parse(readFileSync(again, 'utf8'))).toEqual(project);
    // A flag changes what it names and nothing else.
    const detail = join(folder, 'detail.hone.json');
    expect((await hone('project', again, '--detail', '0.3', '-o', detail)).code).toBe(0);
    expect(JSON.parse(readFileSync(detail, 'utf8'))).toEqual({ ...project, rig: { ...project.rig, detail: 0.3 } });
    // A version 1 file (as Hone wrote it before) opens and is saved as version 2.
    const v1 = join(folder, 'v1.hone.json');
    const { limits: _l, pins: _p, cuts: _c, ...old } = project;
    writeFileSync(v1, JSON.stringify({ ...old, version: 1, skeletonEdits: [], animation: { ...old.animation, pins: [] } }));
    const v2 = join(folder, 'v2.hone.json');
    expect((await hone('project', v1, '-o', v2)).code).toBe(0);
    expect(JSON.parse(readFileSync(v2, 'utf8'))).toMatchObject({ version: 2, skeletonEdits: [], animation: { ikTargets: project.animation.ikTargets } });
  });

  it('exports a project whose animation keys an IK target: the frames follow the target', async () => {
    const made = join(folder, 'ik.hone.json');
    expect((await hone('project', sprite, '--motion', 'sway', '-o', made)).code).toBe(0);
    const project = JSON.parse(readFileSync(made, 'utf8'));
    const still = { ...project, animation: { ...project.animation, rotations: [], figure: [], duration: 1, fps: 4, loop: false } };
    const plain = join(folder, 'still.hone.json');
    writeFileSync(plain, JSON.stringify(still));
    const { rig } = await import('@hone/core').then(async (core) => {
      const parsed = core.parseProject(readFileSync(plain, 'utf8'));
      return { rig: core.buildRig(core.projectPicture(parsed), core.projectRigOptions(parsed, false)) };
    });
    // The end joint farthest from the picture's centre, pulled 12 px right and up over the second.
    const J = rig.skeleton.joints;
    let end = -1;
    for (let j = 0; j < rig.skeleton.jointKinds.length; j++) if (rig.skeleton.jointKinds[j] === 0 && (end < 0 || J[2 * j + 1] < J[2 * end + 1])) end = j;
    const keyed = { ...still, animation: { ...still.animation, ikTargets: [{ id: end, keys: [{ time: 0, x: J[2 * end], y: J[2 * end + 1], easing: 'linear' }, { time: 1, x: J[2 * end] + 12, y: J[2 * end + 1] - 12, easing: 'linear' }] }] } };
    const ik = join(folder, 'keyed.hone.json');
    writeFileSync(ik, JSON.stringify(keyed));
    const frames = async (file: string, out: string) => {
      const r = await hone('export', file, '--format', 'png-sequence', '--size', '80x80', '--deformation', 'rigid', '-o', join(folder, out));
      expect(r.code, r.stderr).toBe(0);
      return Promise.all([1, 5].map(async (i) => (await sharp(join(folder, `${out.replace('.png', '')}-000${i}.png`)).raw().toBuffer()).toString('hex')));
    };
    const [a0, a4] = await frames(plain, 'still.png');
    const [b0, b4] = await frames(ik, 'ik.png');
    expect(a0).toBe(a4); // nothing keyed: a still
    expect(b0).toBe(a0); // the first key holds the joint where it is
    expect(b4).not.toBe(a4); // the last moved the limb
  });

  it('refuses a damaged or foreign project with one line and overwrites nothing', async () => {
    const damaged = join(folder, 'damaged.hone.json');
    const good = readFileSync(join(folder, 'char.hone.json'), 'utf8');
    writeFileSync(damaged, good.slice(0, 500));
    const keep = join(folder, 'keep.gif');
    writeFileSync(keep, 'old');
    const result = await hone('export', damaged, '--format', 'gif', '-o', keep);
    expect(result.code).toBe(1);
    expect(result.stderr).toMatch(/^hone export: .*damaged\.hone\.json: damaged: not valid JSON.*\[NOT_A_PROJECT\]\n$/);
    writeFileSync(damaged, '{"format": "hone-rig", "version": 1}');
    expect((await hone('export', damaged, '--format', 'gif', '-o', keep)).stderr).toMatch(/not a Hone project .*\[NOT_A_PROJECT\]/);
    expect(readFileSync(keep, 'utf8')).toBe('old');
    expect((await hone('export', sprite, '--format', 'bmp', '-o', keep)).stderr).toMatch(/--format must be one of/);
    expect((await hone('export', sprite, '--format', 'gif', '--size', '12', '-o', keep)).stderr).toMatch(/--size needs WxH/);
    expect(readdirSync(folder).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('Ctrl+C stops a long export: interrupted status, nothing written, no temporary file', async () => {
    const work = temporaryFolder();
    const out = join(work, 'long.gif');
    const bin = resolve(import.meta.dirname, '../bin/hone.js');
    const child = spawn(process.execPath, [bin, 'export', sprite, '--format', 'gif', '--duration', '120', '--fps', '30', '--size', '400x400', '-o', out], { stdio: ['ignore', 'ignore', 'pipe'] });
    let stderr = '';
    child.stderr.on('data', (d) => (stderr += d));
    await new Promise((r) => setTimeout(r, 5000));
    child.kill('SIGINT');
    const [code, signal] = await new Promise<[number | null, string | null]>((r) => child.on('exit', (c, s) => r([c, s])));
    // Killed by SIGINT after cleaning up: a shell reports 130.
    expect(signal === 'SIGINT' || code === 130, `${code} ${signal} ${stderr}`).toBe(true);
    expect(stderr).toMatch(/cancelled, nothing written/);
    expect(existsSync(out)).toBe(false);
    expect(readdirSync(work)).toEqual([]);
  }, 20_000);
});
