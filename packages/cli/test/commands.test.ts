import { describe, expect, it, beforeAll } from 'vitest';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import sharp from 'sharp';
import { checkSkeleton, checkTriMesh, rigFromJson, type RigJson } from '@hone/core';
import { paintStickFigure } from '../../core/test/helpers/paintShapes.ts';
import { hone, temporaryFolder, writePng } from './cliHarness.ts';

const figure = paintStickFigure(400);
let folder: string;
let figurePath: string;

beforeAll(async () => {
  folder = temporaryFolder();
  figurePath = await writePng(folder, 'figure.png', figure.picture);
});

describe('hone rig', () => {
  it('writes hone-rig v1 JSON with every contract field', async () => {
    const out = join(folder, 'figure.rig.json');
    const result = await hone('rig', figurePath, '-o', out);
    expect(result).toMatchObject({ code: 0, stderr: '' });
    const rig = JSON.parse(readFileSync(out, 'utf8')) as RigJson;
    expect(rig).toMatchObject({ format: 'hone-rig', version: 1, width: 400, height: 400, source: 'background' });
    expect(rig.holes).toEqual([]);
    expect(rig.triangulation.vertices).toEqual(rig.contour);
    expect(rig.triangulation.triangles).toHaveLength(rig.contour.length - 2);
    expect(rig.triangulation.classes).toHaveLength(rig.triangulation.triangles.length);
    for (const edge of rig.axis.edges) for (const id of edge) expect(id).toBeLessThan(rig.axis.vertices.length);
    const kinds = rig.skeleton.joints.map((j) => j.kind);
    expect(kinds.filter((k) => k === 'end')).toHaveLength(5);
    // The JSON reads back into a mesh and skeleton that pass the shipped invariant checks.
    const loaded = rigFromJson(rig);
    expect(checkTriMesh(loaded.mesh)).toEqual([]);
    expect(checkSkeleton(loaded.skeleton)).toEqual([]);
  });

  it('prints to stdout without -o, and reads a stroke file', async () => {
    const stroke = join(folder, 'stroke.json');
    const points: [number, number][] = [];
    for (let i = 0; i < 60; i++) {
      const a = (i / 60) * 2 * Math.PI;
      points.push([200 + 150 * Math.cos(a), 200 + 60 * Math.sin(a)]);
    }
    writeFileSync(stroke, JSON.stringify({ points }));
    const result = await hone('rig', stroke);
    expect(result.code).toBe(0);
    const rig = JSON.parse(result.stdout) as RigJson;
    expect(rig.source).toBe('stroke');
    expect(rig.skeleton.bones.length).toBeGreaterThan(0);
  });
});

describe('hone pick', () => {
  it('picks the left arm with its pivot at the shoulder', async () => {
    const out = join(folder, 'pick.rig.json');
    await hone('rig', figurePath, '-o', out);
    const result = await hone('pick', out, '--at', `${figure.leftHand[0] + 20},${figure.leftHand[1] - 5}`);
    expect(result.code).toBe(0);
    const pick = JSON.parse(result.stdout);
    expect(Object.keys(pick).sort()).toEqual(['bone', 'fallback', 'pivot', 'tip', 'triangles']);
    const [px, py] = pick.pivot;
    expect(Math.hypot(px - figure.shoulder[0], py - figure.shoulder[1])).toBeLessThan(45);
    expect(pick.tip[0]).toBeLessThan(110);
    expect(pick.triangles.length).toBeGreaterThan(0);
  });
});

describe('hone pose', () => {
  it('turns the picked arm and leaves far pixels alone', async () => {
    const out = join(folder, 'posed.png');
    const result = await hone('pose', figurePath, '--at', `${figure.leftHand[0] + 20},${figure.leftHand[1]}`, '--rotate', '60', '-o', out);
    expect(result).toMatchObject({ code: 0, stderr: '' });
    const { data, info } = await sharp(readFileSync(out)).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
    expect([info.width, info.height]).toEqual([400, 400]);
    const dark = (x: number, y: number) => data[4 * (y * 400 + x)] < 128;
    // The hand was at (60, 190): after +60° (clockwise on screen) about the shoulder it swings up.
    expect(dark(62, 190)).toBe(false);
    // The right arm, the legs and the head did not move.
    expect(dark(330, 189)).toBe(true);
    expect(dark(200, 60)).toBe(true);
    expect(dark(140, 350)).toBe(true);
  });
});

describe('hone bench', () => {
  it('prints median milliseconds per stage and sizes as JSON', async () => {
    const result = await hone('bench', figurePath, '--runs', '3');
    expect(result.code).toBe(0);
    const bench = JSON.parse(result.stdout);
    const [entry] = bench.results;
    expect(Object.keys(entry.medianMs).sort()).toEqual(['axis', 'contour', 'decode', 'mask', 'skeleton', 'total', 'triangulate']);
    for (const value of Object.values(entry.medianMs)) expect(value).toBeGreaterThanOrEqual(0);
    expect(entry.sizes.triangles).toBe(entry.sizes.contourPoints - 2);
  });
});

describe('hone --help', () => {
  it('lists every command', async () => {
    const result = await hone('--help');
    expect(result.code).toBe(0);
    for (const name of ['rig', 'pick', 'pose', 'bench']) expect(result.stdout).toContain(`hone ${name}`);
  });

  it('rejects an unknown command', async () => {
    expect((await hone('fly')).code).toBe(1);
  });
});

export { existsSync };
