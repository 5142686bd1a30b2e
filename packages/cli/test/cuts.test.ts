// The CLI's cut flags: `rig` and `pose` take --cuts cuts.json and --no-inner-lines; bad cut files fail on one line.
import { describe, expect, it, beforeAll } from 'vitest';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import sharp from 'sharp';
import { rigFromJson, type RigJson } from '@hone/core';
import { armStroke, foldedArmDrawing, defaultArm } from '../../core/test/cuts/foldedArmDrawing.ts';
import { hone, temporaryFolder, writePng } from './cliHarness.ts';

let folder: string;
let drawing: string;
let plainBody: string;
let cutsFile: string;

beforeAll(async () => {
  folder = temporaryFolder();
  drawing = await writePng(folder, 'folded.png', foldedArmDrawing());
  plainBody = await writePng(folder, 'body.png', foldedArmDrawing({ armLine: false }));
  cutsFile = join(folder, 'cuts.json');
  const stroke = armStroke();
  writeFileSync(cutsFile, JSON.stringify([Array.from({ length: stroke.length / 2 }, (_, i) => [stroke[2 * i], stroke[2 * i + 1]])]));
});

async function rigJson(...args: string[]): Promise<RigJson> {
  const result = await hone('rig', ...args);
  expect(result.stderr).toBe('');
  expect(result.code).toBe(0);
  return JSON.parse(result.stdout) as RigJson;
}

const endCount = (json: RigJson) => json.skeleton.joints.filter((j) => j.kind === 'end').length;

describe('hone rig: inner lines and --cuts', () => {
  it('inner lines are on by default for a drawing: the JSON lists one cut and the arm has its own end', async () => {
    const json = await rigJson(drawing);
    const off = await rigJson(drawing, '--no-inner-lines');
    expect(json.source).toBe('ink');
    expect(json.cuts).toHaveLength(1);
    expect(off.cuts).toBeUndefined();
    expect(endCount(json)).toBe(endCount(off) + 1);
    // The JSON is still a well-formed rig (the slit is two contour sides, so the mesh links back as it was).
    expect(rigFromJson(json).cuts).toHaveLength(1);
  });

  it('--cuts with --no-inner-lines: the stroke alone makes the arm a limb', async () => {
    const json = await rigJson(drawing, '--no-inner-lines', '--cuts', cutsFile);
    expect(json.cuts).toHaveLength(1);
    expect(endCount(json)).toBe(endCount(await rigJson(drawing, '--no-inner-lines')) + 1);
  });

  it('--cuts on a body without inner lines cuts it too', async () => {
    const json = await rigJson(plainBody, '--cuts', cutsFile);
    expect(json.cuts).toHaveLength(1);
  });

  it.each([
    ['not JSON', '{oops', /not JSON/],
    ['not a list', '{"points": []}', /list of polylines/],
    ['a one-point cut', '[[[1, 2]]]', /cut 0 must be a list of at least 2/],
    ['a bad point', '[[[1, 2], [3, "x"]]]', /cut 0 point 1/],
  ])('a cuts file that is %s fails on one line with BAD_CUTS', async (_, text, message) => {
    const path = join(folder, 'bad-cuts.json');
    writeFileSync(path, text);
    const result = await hone('rig', drawing, '--cuts', path);
    expect(result.code).toBe(1);
    expect(result.stdout).toBe('');
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(message);
    expect(result.stderr).toContain('BAD_CUTS');
    expect(result.stderr).toContain('bad-cuts.json');
  });

  it('a missing cuts file fails on one line naming it', async () => {
    const result = await hone('rig', drawing, '--cuts', join(folder, 'nope.json'));
    expect(result.code).toBe(1);
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toContain('nope.json');
  });
});

describe('hone pose with cuts', () => {
  async function posed(...args: string[]): Promise<Uint8Array> {
    const out = join(folder, `posed-${Math.random().toString(36).slice(2)}.png`);
    const degrees = args[0] === '--rotate' ? [] : ['--rotate', '92'];
    const result = await hone('pose', drawing, '--at', '125,155', ...degrees, '-o', out, ...args);
    expect(result.stderr).toBe('');
    expect(result.code).toBe(0);
    const { data } = await sharp(readFileSync(out)).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
    return new Uint8Array(data);
  }

  /** Mean grey on the forearm's rest centre line (its far half). */
  function forearmGrey(data: Uint8Array): number {
    let sum = 0;
    let count = 0;
    for (let s = 0.5; s <= 0.95; s += 0.05) {
      const x = Math.round(defaultArm.shoulder[0] + s * 98);
      const y = Math.round(defaultArm.shoulder[1] + s * 60);
      const o = 4 * (y * 220 + x);
      sum += Math.min(data[o], data[o + 1], data[o + 2]);
      count++;
    }
    return sum / count;
  }

  it('the arm picked on the forearm turns out, in front; the body is paper where it was (inner lines or --cuts)', async () => {
    for (const data of [await posed(), await posed('--no-inner-lines', '--cuts', cutsFile)]) {
      expect(forearmGrey(data)).toBeGreaterThan(200);
      // The turned arm's outline is drawn somewhere left of and below the shoulder, outside the body.
      let dark = 0;
      for (let y = 130; y < 240; y++) for (let x = 0; x < 40; x++) if (data[4 * (y * 220 + x)] < 100) dark++;
      expect(dark).toBeGreaterThan(20);
    }
  });

  it('--behind draws the turned part behind the body', async () => {
    // Turned by 25°, the arm still lies over the body: in front its outline shows there, behind the body hides it.
    const front = await posed('--rotate', '25');
    const back = await posed('--rotate', '25', '--behind');
    let differ = 0;
    for (let i = 0; i < front.length; i += 4) if (Math.abs(front[i] - back[i]) > 60) differ++;
    expect(differ).toBeGreaterThan(50);
  });

  it('pose --cuts with a bad file fails with BAD_CUTS', async () => {
    const path = join(folder, 'bad.json');
    writeFileSync(path, '[1]');
    const result = await hone('pose', drawing, '--at', '125,155', '--rotate', '10', '-o', join(folder, 'x.png'), '--cuts', path);
    expect(result.code).toBe(1);
    expect(result.stderr).toContain('BAD_CUTS');
  });
});

describe('hone --help', () => {
  it('documents --cuts and --no-inner-lines for rig and pose', async () => {
    for (const command of ['rig', 'pose']) {
      const result = await hone(command, '--help');
      expect(result.stdout).toContain('--cuts');
      expect(result.stdout).toContain('--no-inner-lines');
    }
  });
});
