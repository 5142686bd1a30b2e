import { describe, expect, it, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { paintStickFigure } from '../../core/test/helpers/paintShapes.ts';
import { hone, temporaryFolder, writePng } from './cliHarness.ts';

const figure = paintStickFigure(400);
let folder: string;
let figurePath: string;

beforeAll(async () => {
  folder = temporaryFolder();
  figurePath = await writePng(folder, 'figure.png', figure.picture);
});

interface MeshJson {
  rest: [number, number][];
  deformed: [number, number][];
  triangles: [number, number, number][];
}

function readMesh(path: string): MeshJson {
  return JSON.parse(readFileSync(path, 'utf8')) as MeshJson;
}

/** Signed doubled area of a triangle; the rest mesh's triangles all share one sign. */
function area(p: [number, number][], [a, b, c]: [number, number, number]): number {
  return (p[b][0] - p[a][0]) * (p[c][1] - p[a][1]) - (p[b][1] - p[a][1]) * (p[c][0] - p[a][0]);
}

function expectNoInversion(mesh: MeshJson) {
  const sign = Math.sign(area(mesh.rest, mesh.triangles[0]));
  for (const t of mesh.triangles) expect(Math.sign(area(mesh.deformed, t))).toBe(sign);
}

describe('hone pose modes and --mesh-out', () => {
  it('rigid FK writes the CDT rest and deformed meshes; the left hand turns about the shoulder', async () => {
    const meshOut = join(folder, 'rigid.mesh.json');
    const result = await hone('pose', figurePath, '--at', '80,185', '--rotate', '-30', '-o', join(folder, 'rigid.png'), '--mesh-out', meshOut);
    expect(result).toMatchObject({ code: 0, stderr: '' });
    const mesh = readMesh(meshOut);
    expect(mesh.deformed).toHaveLength(mesh.rest.length);
    expect(mesh.triangles).toHaveLength(mesh.rest.length - 2);
    const moved = mesh.rest.filter((p, i) => Math.hypot(p[0] - mesh.deformed[i][0], p[1] - mesh.deformed[i][1]) > 1e-6);
    expect(moved.length).toBeGreaterThan(0);
    // Only left-arm vertices move (x < the body's left edge at 166).
    for (const p of moved) expect(p[0]).toBeLessThan(185);
  });

  it('smooth FK skins a refined mesh without inverting a triangle', async () => {
    const meshOut = join(folder, 'smooth.mesh.json');
    const result = await hone('pose', figurePath, '--at', '80,185', '--rotate', '45', '--smooth', '-o', join(folder, 'smooth.png'), '--mesh-out', meshOut);
    expect(result).toMatchObject({ code: 0, stderr: '' });
    const mesh = readMesh(meshOut);
    expect(mesh.rest.length).toBeGreaterThan(400);
    expectNoInversion(mesh);
    // The right hand, far from the left arm, stays put.
    const i = mesh.rest.findIndex((p) => Math.hypot(p[0] - 330, p[1] - 186) < 6);
    expect(Math.hypot(mesh.deformed[i][0] - mesh.rest[i][0], mesh.deformed[i][1] - mesh.rest[i][1])).toBeLessThan(0.5);
  });

  it('jointed FK: the refined mesh’s left hand lands where the rigid turn takes it, the right hand stays, no seam tears', async () => {
    const rigidOut = join(folder, 'rigid-j.mesh.json');
    const jointedOut = join(folder, 'jointed.mesh.json');
    expect(await hone('pose', figurePath, '--at', '80,185', '--rotate', '-30', '-o', join(folder, 'rigid-j.png'), '--mesh-out', rigidOut)).toMatchObject({ code: 0 });
    expect(await hone('pose', figurePath, '--at', '80,185', '--rotate', '-30', '--jointed', '-o', join(folder, 'jointed.png'), '--mesh-out', jointedOut)).toMatchObject({ code: 0, stderr: '' });
    const [rigid, jointed] = [readMesh(rigidOut), readMesh(jointedOut)];
    const nearest = (m: MeshJson, x: number, y: number) => m.rest.reduce((b, p, i) => (Math.hypot(p[0] - x, p[1] - y) < Math.hypot(m.rest[b][0] - x, m.rest[b][1] - y) ? i : b), 0);
    // The left hand's tip, a contour vertex of both meshes (the refined mesh starts with the CDT's vertices).
    const tip = rigid.rest.reduce((b, p, i) => (p[0] < rigid.rest[b][0] ? i : b), 0);
    const j = nearest(jointed, rigid.rest[tip][0], rigid.rest[tip][1]);
    expect(Math.hypot(jointed.rest[j][0] - rigid.rest[tip][0], jointed.rest[j][1] - rigid.rest[tip][1])).toBeLessThan(1e-9);
    expect(Math.hypot(rigid.deformed[tip][0] - rigid.rest[tip][0], rigid.deformed[tip][1] - rigid.rest[tip][1])).toBeGreaterThan(20);
    expect(Math.hypot(jointed.deformed[j][0] - rigid.deformed[tip][0], jointed.deformed[j][1] - rigid.deformed[tip][1])).toBeLessThan(0.5);
    const right = nearest(jointed, 330, 186);
    expect(Math.hypot(jointed.deformed[right][0] - jointed.rest[right][0], jointed.deformed[right][1] - jointed.rest[right][1])).toBe(0);
    // The jointed mesh's edges stretch less than the rigid CDT's hinge.
    const stretch = (m: MeshJson) => Math.max(...m.triangles.flatMap((t) => [0, 1, 2].map((k) => {
      const [a, b] = [t[k], t[(k + 1) % 3]];
      return Math.hypot(m.deformed[a][0] - m.deformed[b][0], m.deformed[a][1] - m.deformed[b][1]) / Math.hypot(m.rest[a][0] - m.rest[b][0], m.rest[a][1] - m.rest[b][1]);
    })));
    console.log(`jointed FK −30°: largest edge stretch ${stretch(jointed).toFixed(2)} (rigid CDT ${stretch(rigid).toFixed(2)})`);
    expect(stretch(jointed)).toBeLessThan(stretch(rigid));
  });

  it('--ik drags the left hand towards a target and --drag moves a point under ARAP', async () => {
    const ikOut = join(folder, 'ik.mesh.json');
    expect((await hone('pose', figurePath, '--ik', '62,190:90,120', '-o', join(folder, 'ik.png'), '--mesh-out', ikOut)).code).toBe(0);
    const ik = readMesh(ikOut);
    expectNoInversion(ik);
    const hand = ik.rest.findIndex((p) => Math.hypot(p[0] - 62, p[1] - 190) < 8);
    expect(ik.deformed[hand][1]).toBeLessThan(190 - 20);

    const arapOut = join(folder, 'arap.mesh.json');
    expect((await hone('pose', figurePath, '--drag', '340,190:340,150', '--pin', '200,200', '-o', join(folder, 'arap.png'), '--mesh-out', arapOut)).code).toBe(0);
    const arap = readMesh(arapOut);
    const dragged = arap.rest.reduce((best, p, i) => (Math.hypot(p[0] - 340, p[1] - 190) < Math.hypot(arap.rest[best][0] - 340, arap.rest[best][1] - 190) ? i : best), 0);
    expect(arap.deformed[dragged][0]).toBeCloseTo(340, 6);
    expect(arap.deformed[dragged][1]).toBeCloseTo(150, 6);
  });

  it('refuses two modes at once and a malformed drag', async () => {
    const two = await hone('pose', figurePath, '--at', '1,1', '--rotate', '5', '--ik', '1,1:2,2', '-o', join(folder, 'x.png'));
    expect(two.code).toBe(1);
    const bad = await hone('pose', figurePath, '--ik', '1,1', '-o', join(folder, 'y.png'));
    expect(bad.stderr).toContain('[BAD_COORDINATES]');
  });
});
