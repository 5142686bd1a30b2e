import { describe, expect, it, beforeAll } from 'vitest';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import sharp from 'sharp';
import { paintShapes, paintStickFigure } from '../../core/test/helpers/paintShapes.ts';
import { hone, temporaryFolder, writePng } from './cliHarness.ts';

let folder: string;
let figurePath: string;

beforeAll(async () => {
  folder = temporaryFolder();
  figurePath = await writePng(folder, 'figure.png', paintStickFigure(200).picture);
});

/** Each bad input must give exit 1, one line on stderr naming the file and the code, no stack, no output file. */
async function expectRefused(args: string[], file: string, code: string) {
  const out = join(folder, `out-${code}-${Math.random().toString(36).slice(2)}`);
  const result = await hone(...args, '-o', out);
  expect(result.code).toBe(1);
  expect(result.stdout).toBe('');
  const lines = result.stderr.trimEnd().split('\n');
  expect(lines).toHaveLength(1);
  expect(lines[0]).toContain(file);
  expect(lines[0]).toContain(`[${code}]`);
  expect(lines[0]).not.toMatch(/\bat .*:\d+/);
  expect(existsSync(out)).toBe(false);
  // No temporary file was left behind either.
  expect(readdirSync(folder).filter((name) => name.endsWith('.tmp'))).toEqual([]);
}

function write(name: string, content: string | Uint8Array): string {
  const path = join(folder, name);
  writeFileSync(path, content);
  return path;
}

describe('bad input is refused with a one-line message', () => {
  it('an empty file', async () => {
    const path = write('empty.png', '');
    await expectRefused(['rig', path], path, 'EMPTY_FILE');
  });

  it('a truncated PNG', async () => {
    const bytes = readFileSync(figurePath);
    const path = write('truncated.png', bytes.subarray(0, Math.floor(bytes.length / 2)));
    await expectRefused(['rig', path], path, 'TRUNCATED_FILE');
  });

  it('a file that is not a picture', async () => {
    const path = write('notes.png', 'these are my notes, not a picture\n');
    await expectRefused(['rig', path], path, 'NOT_A_PICTURE');
  });

  it('an unsupported format (BMP)', async () => {
    const bmp = new Uint8Array(58);
    bmp.set([0x42, 0x4d]);
    const path = write('old.bmp', bmp);
    await expectRefused(['rig', path], path, 'UNSUPPORTED_FORMAT');
  });

  it('a picture with no foreground', async () => {
    const path = await writePng(folder, 'blank.png', paintShapes({ width: 64, height: 64, capsules: [] }));
    await expectRefused(['rig', path], path, 'NO_FOREGROUND');
  });

  it('a picture with nothing but foreground', async () => {
    // Half-transparent everywhere: every pixel is part of the picture's subject.
    const path = await writePng(folder, 'full.png', paintShapes({ width: 64, height: 64, capsules: [[32, 32, 32, 32, 200]], ink: [90, 40, 160, 200] }));
    await expectRefused(['rig', path], path, 'ALL_FOREGROUND');
  });

  it('a picture too large to handle names the limit', async () => {
    const bytes = await sharp({ create: { width: 5000, height: 4000, channels: 3, background: '#ffffff' } }).png().toBuffer();
    const path = write('huge.png', bytes);
    await expectRefused(['rig', path], path, 'PICTURE_TOO_LARGE');
    const result = await hone('rig', path);
    expect(result.stderr).toContain('4096×4096');
  });

  it('a stroke with fewer than 3 distinct points', async () => {
    const path = write('short.json', JSON.stringify({ points: [[0, 0], [10, 10], [10, 10], [0, 0]] }));
    await expectRefused(['rig', path], path, 'TOO_FEW_POINTS');
  });

  it('a stroke with NaN or infinite coordinates', async () => {
    const nan = write('nan.json', '{"points": [[0, 0], [10, null], [20, 5]]}');
    await expectRefused(['rig', nan], nan, 'BAD_COORDINATES');
    const infinite = write('inf.json', '{"points": [[0, 0], [1e999, 3], [20, 5]]}');
    await expectRefused(['rig', infinite], infinite, 'BAD_COORDINATES');
  });

  it('a rig file that is not one', async () => {
    const path = write('fake.rig.json', JSON.stringify({ format: 'something-else' }));
    const result = await hone('pick', path, '--at', '1,2');
    expect(result.code).toBe(1);
    expect(result.stderr.trimEnd().split('\n')).toHaveLength(1);
    expect(result.stderr).toContain(path);
    expect(result.stderr).toContain('[NOT_A_RIG]');
    const garbage = write('garbage.rig.json', '{not json');
    expect((await hone('pick', garbage, '--at', '1,2')).stderr).toContain('[NOT_A_RIG]');
  });

  it('a missing file', async () => {
    const path = join(folder, 'missing.png');
    await expectRefused(['rig', path], path, 'BAD_ARGUMENT');
  });

  it('a pose whose picture is bad leaves no output file', async () => {
    const path = write('bad-pose.png', 'nope');
    await expectRefused(['pose', path, '--at', '1,1', '--rotate', '30'], path, 'NOT_A_PICTURE');
  });
});

describe('the real command', () => {
  const bin = fileURLToPath(new URL('../bin/hone.js', import.meta.url));

  it('runs as a process: help, and a bad file exits 1 with one line', () => {
    const help = spawnSync(process.execPath, [bin, '--help'], { encoding: 'utf8' });
    expect(help.status).toBe(0);
    expect(help.stdout).toContain('hone rig');
    const path = write('spawned.png', 'text');
    const bad = spawnSync(process.execPath, [bin, 'rig', path], { encoding: 'utf8' });
    expect(bad.status).toBe(1);
    expect(bad.stderr.trimEnd().split('\n')).toEqual([expect.stringContaining('[NOT_A_PICTURE]')]);
  });
});

describe('an output that cannot be written', () => {
  it('is one line naming the file, exit 1, nothing left behind', async () => {
    const out = join(folder, 'no-such-folder', 'rig.json');
    const result = await hone('rig', figurePath, '-o', out);
    expect(result.code).toBe(1);
    expect(result.stderr.trimEnd().split('\n')).toEqual([expect.stringContaining(`${out}: cannot write the file: its folder does not exist [CANNOT_WRITE]`)]);
    expect(existsSync(out)).toBe(false);
  });
});
