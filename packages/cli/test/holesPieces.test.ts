// The CLI's hole and piece flags: --holes / --no-holes, --loop-cut, --pieces; the hone-rig contract still holds.
import { describe, expect, it, beforeAll } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { checkTriMesh, rigFromJson, type RigJson } from '@hone/core';
import { kenneyPath } from '../../core/test/helpers/loadPicture.ts';
import { hone, temporaryFolder } from './cliHarness.ts';
import { writeBlobs } from './blobsPicture.ts';

const sprite = kenneyPath('player_walk1'); // its hand touches its leg: one hole, opened by default (--no-open-contacts keeps it)
let folder: string;
let blobs: string;

beforeAll(async () => {
  folder = temporaryFolder();
  blobs = await writeBlobs(folder);
});

async function rigJson(...args: string[]): Promise<RigJson> {
  const result = await hone('rig', ...args);
  expect(result.stderr).toBe('');
  expect(result.code).toBe(0);
  return JSON.parse(result.stdout) as RigJson;
}

describe('hone rig: holes (honoured by default, --no-holes fills them)', () => {
  it('--no-holes: the CDT is the outer contour only (the paper\'s), holes empty', async () => {
    const json = await rigJson(sprite, '--no-holes');
    expect(json.holes).toEqual([]);
    expect(json.triangulation.vertices).toEqual(json.contour);
    expect(json.triangulation.triangles).toHaveLength(json.contour.length - 2);
    expect(json.loopCuts).toEqual([]);
  });

  it('the hole between hand and leg is opened into the contour by default, the skeleton a tree with one more end; --no-open-contacts keeps it', async () => {
    const kept = await rigJson(sprite, '--no-open-contacts');
    expect(kept.holes).toHaveLength(1);
    const json = await rigJson(sprite);
    expect(await rigJson(sprite, '--open-contacts')).toEqual(json);
    expect(json.holes).toEqual([]);
    expect(json.triangulation.vertices).toEqual(json.contour);
    expect(checkTriMesh(rigFromJson(json).mesh)).toEqual([]);
    expect(json.skeleton.bones).toHaveLength(json.skeleton.joints.length - 1);
    const ends = (rig: RigJson) => rig.skeleton.joints.filter((j) => j.kind === 'end').length;
    expect(ends(json)).toBe(ends(kept) + 1);
    // The bridge is reported, from a contour point (the notch, split in two beside it) to the kept hole's ring.
    expect(kept.contacts).toBeUndefined();
    expect(json.contacts).toHaveLength(1);
    const [ox, oy, hx, hy] = json.contacts![0];
    const nearest = (ring: [number, number][], x: number, y: number) => Math.min(...ring.map(([u, v]) => Math.hypot(u - x, v - y)));
    expect(nearest(json.contour, ox, oy)).toBeLessThan(1.5);
    expect(nearest(kept.holes[0], hx, hy)).toBe(0);
  });

  it('holes are honoured by default: the same JSON as --holes', async () => {
    expect(await rigJson(sprite)).toEqual(await rigJson(sprite, '--holes'));
  });

  it('--holes: holes lists the hole used, its points follow the contour in the vertices, one more cycle', async () => {
    const json = await rigJson(sprite, '--holes', '--no-open-contacts');
    expect(json.holes).toHaveLength(1);
    expect(json.triangulation.vertices).toEqual([...json.contour, ...json.holes[0]]);
    expect(json.triangulation.triangles).toHaveLength(json.triangulation.vertices.length - 2 + 2);
    const loaded = rigFromJson(json);
    const ring = (points: [number, number][]) => ({ points: Float64Array.from(points.flat()) });
    expect(checkTriMesh(loaded.mesh, ring(json.contour), json.holes.map(ring))).toEqual([]);
    // pick reads it back and picks.
    const path = join(folder, 'holes.rig.json');
    expect((await hone('rig', sprite, '--holes', '--no-open-contacts', '-o', path)).code).toBe(0);
    const end = json.skeleton.joints.find((j) => j.kind === 'end')!;
    const picked = await hone('pick', path, '--at', `${end.x},${end.y}`);
    expect(picked.code).toBe(0);
    expect(JSON.parse(picked.stdout).triangles.length).toBeGreaterThan(0);
  });

  it('--loop-cut X,Y records the cut chord; --holes with --no-holes is refused', async () => {
    const json = await rigJson(sprite, '--holes', '--no-open-contacts', '--loop-cut', '19,80');
    expect(json.loopCuts).toHaveLength(1);
    for (const id of json.loopCuts![0]) expect(id).toBeLessThan(json.triangulation.vertices.length);
    const both = await hone('rig', sprite, '--holes', '--no-holes');
    expect(both.code).not.toBe(0);
    expect(both.stderr).toMatch(/--holes or --no-holes/);
    const contacts = await hone('rig', sprite, '--open-contacts', '--no-open-contacts');
    expect(contacts.code).not.toBe(0);
    expect(contacts.stderr).toMatch(/--open-contacts or --no-open-contacts/);
  });

  it('pose --holes turns a part and writes the picture', async () => {
    const out = join(folder, 'posed.png');
    const json = await rigJson(sprite, '--holes', '--no-open-contacts');
    const end = json.skeleton.joints.find((j) => j.kind === 'end')!;
    const result = await hone('pose', sprite, '--holes', '--no-open-contacts', '--at', `${end.x},${end.y}`, '--rotate', '20', '-o', out);
    expect(result).toMatchObject({ code: 0, stderr: '' });
    expect(existsSync(out)).toBe(true);
  });
});

describe('hone rig --pieces', () => {
  it('without it: the main piece only, no `pieces` field; with it: the other piece under `pieces`, the speck dropped', async () => {
    const plain = await rigJson(blobs);
    expect(plain.pieces).toBeUndefined();
    const json = await rigJson(blobs, '--pieces');
    for (const key of ['contour', 'holes', 'triangulation', 'axis', 'skeleton'] as const) expect(json[key]).toEqual(plain[key]);
    expect(json.pieces).toHaveLength(1);
    expect(json.pieces![0].skeleton.bones.length).toBeGreaterThan(0);
    for (const [x] of json.pieces![0].contour) expect(x).toBeGreaterThan(120);
    expect(rigFromJson(json).pieces).toHaveLength(2);
    // A smaller speck threshold keeps the speck too.
    expect((await rigJson(blobs, '--pieces', '--min-piece-area', '0')).pieces).toHaveLength(2);
    const bad = await hone('rig', blobs, '--pieces', '--min-piece-area', '2');
    expect(bad.code).not.toBe(0);
    expect(readFileSync(blobs).length).toBeGreaterThan(0);
  });
});
