// The folded arm picked by its own bone (pickCutPart), turned out in front of the body, the body filled where it was.
import { describe, expect, it } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { pickCutPart } from '../../src/cuts/pickCutPart.ts';
import { cutPartDepth } from '../../src/cuts/cutPartDepth.ts';
import { rotatePart } from '../../src/deform/rotatePart.ts';
import { posePicture } from '../../src/render/posePicture.ts';
import { rigToJson } from '../../src/io/rigToJson.ts';
import { rigFromJson } from '../../src/io/rigFromJson.ts';
import { parseCuts } from '../../src/cuts/parseCuts.ts';
import { isHoneError } from '../../src/errors.ts';
import { armStroke, defaultArm, foldedArmDrawing, insideArm } from './foldedArmDrawing.ts';
import type { ClassifiedMesh } from '../../src/types.ts';

const picture = foldedArmDrawing();
const click = [125, 155] as const; // on the forearm

function centroid(mesh: ClassifiedMesh, t: number): [number, number] {
  const [a, b, c] = mesh.triangles.subarray(3 * t, 3 * t + 3);
  const v = mesh.vertices;
  return [(v[2 * a] + v[2 * b] + v[2 * c]) / 3, (v[2 * a + 1] + v[2 * b + 1] + v[2 * c + 1]) / 3];
}

/** Inside the arm's capsule grown by 4 px, or within two arm radii of the shoulder (the arm's base on the outline). */
function inArmOrBase([x, y]: [number, number]): boolean {
  return insideArm(x, y, defaultArm, 4) || Math.hypot(x - defaultArm.shoulder[0], y - defaultArm.shoulder[1]) < 2 * defaultArm.radius;
}

function area(mesh: ClassifiedMesh, ts: Iterable<number>): number {
  let sum = 0;
  const v = mesh.vertices;
  for (const t of ts) {
    const [a, b, c] = mesh.triangles.subarray(3 * t, 3 * t + 3);
    sum += Math.abs((v[2 * b] - v[2 * a]) * (v[2 * c + 1] - v[2 * a + 1]) - (v[2 * c] - v[2 * a]) * (v[2 * b + 1] - v[2 * a + 1])) / 2;
  }
  return sum;
}

describe.each([
  ['inner lines', () => buildRig(picture)],
  ['one cut stroke', () => buildRig(picture, { innerLines: false, cuts: [armStroke()] })],
])('the folded arm found by %s', (_, build) => {
  const rig = build();
  const part = pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts, click[0], click[1], rig.loopCuts);

  it('a click on the forearm picks the arm, and only the arm: every region triangle inside it, most of it covered', () => {
    expect(part.fallback).toBe(false);
    expect(part.triangles.length).toBeGreaterThan(10);
    // Inside the arm (grown by the slit's offset), or at its base where it meets the body's outline (the shoulder).
    for (const t of part.triangles) expect(inArmOrBase(centroid(rig.mesh, t))).toBe(true);
    const capsule = Math.PI * defaultArm.radius ** 2 + 2 * defaultArm.radius * Math.hypot(98, 60);
    // The arm's region: the capsule less its half-cap at the shoulder and what lies outside the torso.
    expect(area(rig.mesh, part.triangles)).toBeGreaterThan(0.7 * capsule);
    // At most the capsule grown by 3 px (an inner line's slit runs along the drawn line's outer edge).
    const grown = Math.PI * (defaultArm.radius + 3) ** 2 + 2 * (defaultArm.radius + 3) * Math.hypot(98, 60);
    expect(area(rig.mesh, part.triangles)).toBeLessThan(grown);
    // The pivot is at the shoulder end, the tip at the hand.
    const { joints } = rig.skeleton;
    expect(Math.hypot(joints[2 * part.tipJoint] - 150, joints[2 * part.tipJoint + 1] - 170)).toBeLessThan(defaultArm.radius);
    expect(Math.hypot(joints[2 * part.pivotJoint] - defaultArm.shoulder[0], joints[2 * part.pivotJoint + 1] - defaultArm.shoulder[1])).toBeLessThan(30);
  });

  it('turned out, the arm is drawn in front of the body and the body is filled with paper where it was', () => {
    const px = rig.skeleton.joints[2 * part.pivotJoint];
    const py = rig.skeleton.joints[2 * part.pivotJoint + 1];
    const deformed = rotatePart(rig.mesh.vertices, rig.mesh.triangles, part.triangles, px, py, 1.6);
    const depth = cutPartDepth(rig.mesh, rig.cuts, part.triangles);
    expect(depth.hidesBody).toBeDefined();
    const posed = posePicture(picture, rig.mask!, rig.mesh.vertices, deformed, rig.mesh.triangles, depth);
    // Where the forearm was (its centre line, away from the shoulder), the body is now paper: light, opaque.
    for (const s of [0.5, 0.7, 0.9]) {
      const x = Math.round(defaultArm.shoulder[0] + s * 98);
      const y = Math.round(defaultArm.shoulder[1] + s * 60);
      const o = 4 * (y * picture.width + x);
      expect(posed.data[o + 3]).toBe(255);
      expect(Math.min(posed.data[o], posed.data[o + 1], posed.data[o + 2])).toBeGreaterThan(200);
    }
    // Nothing of the arm is left where it was: no dark pixel inside the old capsule (2 px in from its drawn outline).
    let dark = 0;
    for (let y = 0; y < picture.height; y++) {
      for (let x = 0; x < picture.width; x++) {
        if (!insideArm(x, y, defaultArm, -2) || Math.hypot(x - defaultArm.shoulder[0], y - defaultArm.shoulder[1]) < 30) continue;
        const o = 4 * (y * picture.width + x);
        if (Math.max(posed.data[o], posed.data[o + 1], posed.data[o + 2]) < 100) dark++;
      }
    }
    expect(dark).toBe(0);
  });

  it('at rest, with the depth order, the picture is itself wherever it was', () => {
    const depth = cutPartDepth(rig.mesh, rig.cuts, part.triangles);
    const posed = posePicture(picture, rig.mask!, rig.mesh.vertices, rig.mesh.vertices, rig.mesh.triangles, depth);
    const plain = posePicture(picture, rig.mask!, rig.mesh.vertices, rig.mesh.vertices, rig.mesh.triangles);
    let differ = 0;
    for (let i = 0; i < posed.data.length; i++) if (Math.abs(posed.data[i] - plain.data[i]) > 2) differ++;
    expect(differ).toBe(0);
  });

  it('sent behind (layer -1), the body is drawn over the turned arm where they overlap', () => {
    const px = rig.skeleton.joints[2 * part.pivotJoint];
    const py = rig.skeleton.joints[2 * part.pivotJoint + 1];
    // A small turn: the arm still overlaps the body, so front and behind differ there.
    const deformed = rotatePart(rig.mesh.vertices, rig.mesh.triangles, part.triangles, px, py, 0.4);
    const front = posePicture(picture, rig.mask!, rig.mesh.vertices, deformed, rig.mesh.triangles, cutPartDepth(rig.mesh, rig.cuts, part.triangles, 1));
    const back = posePicture(picture, rig.mask!, rig.mesh.vertices, deformed, rig.mesh.triangles, cutPartDepth(rig.mesh, rig.cuts, part.triangles, -1));
    let differ = 0;
    for (let i = 0; i < front.data.length; i += 4) if (Math.abs(front.data[i] - back.data[i]) > 60) differ++;
    expect(differ).toBeGreaterThan(50);
  });
});

describe('the paper without cuts', () => {
  it('pickCutPart with no cuts is pickPart', () => {
    const rig = buildRig(picture, { innerLines: false });
    expect(pickCutPart(rig.skeleton, rig.mesh, rig.axis, [], 125, 155)).toEqual(pickPart(rig.skeleton, rig.mesh, 125, 155));
    expect(cutPartDepth(rig.mesh, [], new Uint32Array([0, 1]))).toEqual({});
  });
});

describe('cuts in the rig JSON', () => {
  it('rigToJson writes the cuts, rigFromJson reads them back; a rig without cuts has no cuts field', () => {
    const rig = buildRig(picture);
    const json = rigToJson(rig);
    expect(json.cuts).toHaveLength(1);
    const loaded = rigFromJson(JSON.parse(JSON.stringify(json)));
    expect(loaded.cuts).toHaveLength(1);
    expect(loaded.cuts[0].length).toBe(rig.cuts[0].length);
    for (let i = 0; i < rig.cuts[0].length; i++) expect(loaded.cuts[0][i]).toBeCloseTo(rig.cuts[0][i], 2);
    expect(loaded.mesh.neighbors).toEqual(rig.mesh.neighbors);
    expect('cuts' in rigToJson(buildRig(picture, { innerLines: false }))).toBe(false);
  });

  it('rigFromJson rejects a malformed cuts field with NOT_A_RIG', () => {
    const json = { ...rigToJson(buildRig(picture)), cuts: [[[1, 'x']]] };
    expect(() => rigFromJson(json)).toThrow(/cuts\[0\]/);
  });
});

describe('parseCuts', () => {
  it('reads polylines, also under "cuts"', () => {
    expect(parseCuts([[[1, 2], [3, 4]]])).toEqual([Float64Array.of(1, 2, 3, 4)]);
    expect(parseCuts({ cuts: [] })).toEqual([]);
  });

  it.each([
    [{}, /list of polylines/],
    [[[[1, 2]]], /cut 0 must be a list of at least 2/],
    [[[[1, 2], [3, null]]], /cut 0 point 1/],
    [[[[1, 2], [3]]], /cut 0 point 1/],
  ])('rejects %j with BAD_CUTS', (value, message) => {
    try {
      parseCuts(value, 'c.json');
      expect.unreachable();
    } catch (error) {
      expect(isHoneError(error) && error.code).toBe('BAD_CUTS');
      expect((error as Error).message).toMatch(message);
    }
  });
});

describe('enclosedByCuts', () => {
  it('the folded arm\'s triangles are the ones its cut encloses; a rig without cuts has none', async () => {
    const { enclosedByCuts } = await import('../../src/cuts/enclosedByCuts.ts');
    const rig = buildRig(picture);
    const enclosed = enclosedByCuts(rig.mesh, rig.cuts);
    const inArm = [...enclosed.keys()].filter((t) => enclosed[t] === 1);
    expect(inArm.length).toBeGreaterThan(10);
    for (const t of inArm) expect(inArmOrBase(centroid(rig.mesh, t))).toBe(true);
    const part = pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts, click[0], click[1]);
    // Most of the picked arm is enclosed (the base near the shoulder lies beyond the cut's chord).
    expect(inArm.filter((t) => part.triangles.includes(t)).length).toBeGreaterThan(0.6 * part.triangles.length);
    expect(enclosedByCuts(rig.mesh, []).every((c) => c === 0)).toBe(true);
  });
});
