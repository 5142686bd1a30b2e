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
    expect(JSON.parse(readFileSync(project, 'utf8'))).toMatchObject({ format: 'hone-project', version: 1, animation: { name: 'sway' } });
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
