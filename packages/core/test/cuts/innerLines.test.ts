// findInnerLines on generated line drawings and on the four shared drawings; the pipeline with inner lines and cuts.
import { describe, expect, it } from 'vitest';
import { findInnerLines } from '../../src/cuts/findInnerLines.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import { JointKind } from '../../src/types.ts';
import { loadPicture, drawingPath, drawingNames } from '../helpers/loadPicture.ts';
import { armStroke, defaultArm, foldedArmDrawing, insideArm } from './foldedArmDrawing.ts';

const ends = (rig: ReturnType<typeof buildRig>) => rig.skeleton.jointKinds.filter((k) => k === JointKind.end).length;

function lengthOf(line: Float64Array): number {
  let sum = 0;
  for (let i = 2; i < line.length; i += 2) sum += Math.hypot(line[i] - line[i - 2], line[i + 1] - line[i - 1]);
  return sum;
}

describe('findInnerLines', () => {
  it('finds the outline of an arm folded across the body: one line, along the arm, about as long as its outline', () => {
    const picture = foldedArmDrawing();
    const { mask } = computeMask(picture);
    const { lines, gap } = findInnerLines(picture, mask);
    expect(lines).toHaveLength(1);
    const line = lines[0];
    // Every point lies just outside the arm's drawn outline (moved off it by the half width + 1 px, ± the thinning's pixel).
    for (let i = 0; i < line.length; i += 2) {
      expect(insideArm(line[i], line[i + 1], defaultArm, 4.5)).toBe(true);
      expect(insideArm(line[i], line[i + 1], defaultArm, -defaultArm.radius + 10)).toBe(false);
    }
    // Two sides of 117 px and a half circle of 41 px, less what was peeled near the outline at the shoulder.
    const full = 2 * Math.hypot(98, 60) + Math.PI * defaultArm.radius;
    expect(lengthOf(line)).toBeGreaterThan(0.75 * full);
    expect(lengthOf(line)).toBeLessThan(full + 5);
    expect(gap).toBeGreaterThan(2);
    expect(gap).toBeLessThan(12);
  });

  it('leaves faces and buttons alone: small rings inside the body are not lines', () => {
    const picture = foldedArmDrawing({ armLine: false, extras: [[98, 35, 4], [122, 35, 4], [110, 130, 5], [110, 160, 5], [110, 190, 5]] });
    const { mask } = computeMask(picture);
    expect(findInnerLines(picture, mask).lines).toEqual([]);
  });

  it('a body without inner lines gives none, and the rig is exactly the one without inner lines', () => {
    const picture = foldedArmDrawing({ armLine: false });
    expect(findInnerLines(picture, computeMask(picture).mask).lines).toEqual([]);
    const a = buildRig(picture);
    const b = buildRig(picture, { innerLines: false });
    expect(a.cuts).toEqual([]);
    expect(a.polygon.points).toEqual(b.polygon.points);
    expect(a.skeleton.joints).toEqual(b.skeleton.joints);
  });

  it('the four shared drawings: no inner line passes the rule, so their rigs are unchanged (faces, buttons, belts)', async () => {
    for (const name of drawingNames) {
      const picture = await loadPicture(drawingPath(name, 'texture.png'));
      const plain = buildRig(picture, { innerLines: false });
      const found = findInnerLines(picture, plain.mask!);
      expect(found.lines, name).toEqual([]);
      const withLines = buildRig(picture);
      expect(withLines.skeleton.bones.length, name).toBe(plain.skeleton.bones.length);
      expect(ends(withLines), name).toBe(ends(plain));
    }
  }, 20_000);
});

describe('buildRig with inner lines (on by default for drawings)', () => {
  const picture = foldedArmDrawing();

  it('the arm becomes a limb of its own: one cut, one more end (the hand), and more bones', () => {
    const plain = buildRig(picture, { innerLines: false });
    const rig = buildRig(picture);
    expect(rig.source).toBe('ink');
    expect(plain.cuts).toEqual([]);
    expect(rig.cuts).toHaveLength(1);
    expect(ends(rig)).toBe(ends(plain) + 1);
    expect(rig.skeleton.bones.length).toBeGreaterThan(plain.skeleton.bones.length);
    // One end joint lies in the hand.
    const { joints, jointKinds } = rig.skeleton;
    const hand = [...jointKinds.keys()].filter((j) => jointKinds[j] === JointKind.end && Math.hypot(joints[2 * j] - 150, joints[2 * j + 1] - 170) < defaultArm.radius);
    expect(hand).toHaveLength(1);
  });

  it('a cut stroke does the same as the inner line, with inner lines off', () => {
    // The user's stroke: in from the body's left side under the arm, along the arm's lower edge, round the hand, back along the upper edge.
    const stroke = armStroke();
    const rig = buildRig(picture, { innerLines: false, cuts: [stroke] });
    expect(rig.cuts).toHaveLength(1);
    expect(ends(rig)).toBe(ends(buildRig(picture, { innerLines: false })) + 1);
  });
});
