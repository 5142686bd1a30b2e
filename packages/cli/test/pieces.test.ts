// `hone pose --pieces`: every piece posed, the piece under the click turns, attached pieces follow; without
// --pieces the output is byte for byte what the one-piece pipeline gives.
import { describe, expect, it, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import sharp from 'sharp';
import { buildRig, encodePng, pickPart, posePicture, rotatePart, type Picture } from '@hone/core';
import { cutPartDepth } from '../../core/src/cuts/cutPartDepth.ts';
import { paintShapes, type Capsule } from '../../core/test/helpers/paintShapes.ts';
import { hone, temporaryFolder, writePng } from './cliHarness.ts';

const figure: Capsule[] = [
  [120, 90, 120, 200, 22], [120, 70, 120, 70, 26], [120, 130, 60, 180, 9], [120, 130, 180, 180, 9],
  [120, 200, 95, 285, 10], [120, 200, 145, 285, 10],
];
const hatCapsule: Capsule = [95, 28, 145, 28, 10];
const picture = paintShapes({ width: 240, height: 300, capsules: [...figure, hatCapsule, [20, 20, 20, 20, 2]] });
let folder: string;
let input: string;

beforeAll(async () => {
  folder = temporaryFolder();
  input = await writePng(folder, 'hat.png', picture);
});

async function pose(name: string, ...args: string[]): Promise<Picture> {
  const out = join(folder, name);
  const result = await hone('pose', input, ...args, '-o', out);
  expect(result.stderr).toBe('');
  expect(result.code).toBe(0);
  const { data, info } = await sharp(out).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
  return { width: info.width, height: info.height, data: new Uint8Array(data) };
}

const inkAt = (p: Picture, x: number, y: number) => p.data[4 * (y * p.width + x)] < 128;
/** Ink pixels in the hat's rest box. */
function hatInk(p: Picture): number {
  let n = 0;
  for (let y = 18; y <= 38; y++) for (let x = 85; x <= 155; x++) n += inkAt(p, x, y) ? 1 : 0;
  return n;
}

describe('hone pose --pieces', () => {
  it('without --pieces: byte-identical to the one-piece pipeline (pick, rigid turn, posePicture)', async () => {
    const out = join(folder, 'plain.png');
    expect((await hone('pose', input, '--at', '120,60', '--rotate', '30', '-o', out)).code).toBe(0);
    const rig = buildRig(picture, { detail: 0.5, skeleton: { bendJoints: true }, holes: false, innerLines: true });
    const part = pickPart(rig.skeleton, rig.mesh, 120, 60);
    const px = rig.skeleton.joints[2 * part.pivotJoint];
    const py = rig.skeleton.joints[2 * part.pivotJoint + 1];
    const deformed = rotatePart(rig.mesh.vertices, rig.mesh.triangles, part.triangles, px, py, Math.PI / 6);
    const expected = encodePng(posePicture(picture, rig.mask!, rig.mesh.vertices, deformed, rig.mesh.triangles, cutPartDepth(rig.mesh, [], part.triangles, 1)));
    expect(Buffer.compare(readFileSync(out), Buffer.from(expected))).toBe(0);
  });

  it('--pieces: the head turns and the hat stays; with --attach auto (or 1:BONE) the hat goes with the head', async () => {
    const before = hatInk(picture);
    expect(before).toBeGreaterThan(600);
    const alone = await pose('alone.png', '--pieces', '--at', '120,60', '--rotate', '30');
    expect(hatInk(alone)).toBe(before);
    const auto = await pose('auto.png', '--pieces', '--attach', 'auto', '--at', '120,60', '--rotate', '30');
    expect(hatInk(auto)).toBeLessThan(before / 2);
    // The head bone, as `rig --pieces` numbers it, is the one auto chose.
    const json = JSON.parse((await hone('rig', input, '--pieces')).stdout);
    const headBone = json.skeleton.bones.findIndex(([a, b]: [number, number]) => Math.min(json.skeleton.joints[a].y, json.skeleton.joints[b].y) < 80);
    expect(headBone).toBeGreaterThanOrEqual(0);
    const named = await pose('named.png', '--pieces', '--attach', `1:${headBone}`, '--at', '120,60', '--rotate', '30');
    expect(Buffer.compare(Buffer.from(named.data), Buffer.from(auto.data))).toBe(0);
  });

  it('--pieces: a click on the hat turns the hat only; an arm turn leaves the attached hat in place', async () => {
    const plain = await pose('plain-pieces.png', '--pieces', '--at', '70,175', '--rotate', '0');
    const hat = await pose('hat-turned.png', '--pieces', '--at', '138,28', '--rotate', '60');
    expect(hatInk(hat)).toBeLessThan(hatInk(picture));
    // The body is untouched below the hat's reach (the turned hat lies over the head, its pale anti-aliased rim too).
    let lost = 0;
    for (let y = 100; y < 300; y++) for (let x = 0; x < 240; x++) lost += inkAt(plain, x, y) && !inkAt(hat, x, y) ? 1 : 0;
    expect(lost).toBe(0);
    const arm = await pose('arm.png', '--pieces', '--attach', 'auto', '--at', '66,175', '--rotate', '40');
    expect(hatInk(arm)).toBe(hatInk(picture));
  });

  it('refuses a bad --attach and modes other than --at --rotate, with one line and BAD_ARGUMENT', async () => {
    for (const args of [['--attach', 'hat'], ['--attach', '7:0'], ['--attach', '1:999']]) {
      const result = await hone('pose', input, '--pieces', ...args, '--at', '120,60', '--rotate', '30', '-o', join(folder, 'x.png'));
      expect(result.code).toBe(1);
      expect(result.stderr).toMatch(/BAD_ARGUMENT/);
      expect(result.stderr.trim().split('\n')).toHaveLength(1);
    }
    const ik = await hone('pose', input, '--pieces', '--ik', '66,175:80,120', '-o', join(folder, 'x.png'));
    expect(ik.code).toBe(1);
    expect(ik.stderr).toMatch(/--pieces poses with --at/);
  });
});
