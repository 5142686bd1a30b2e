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
