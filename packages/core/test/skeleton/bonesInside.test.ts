// Named after a bug: char4's left leg hangs from the pelvis along the skirt's hem and then down a thin leg; its
// bone, one chord from the branch point to the foot, crossed the gap between the legs (bend detection measures in
// local widths, and along the wide hem the width is large). splitBonesLeavingShape splits any bone whose chord
// runs outside the outline.
import { describe, expect, it } from 'vitest';
import { buildRig, type Rig } from '../../src/pipeline/buildRig.ts';
import { lengthOutside, outlineSegments } from '../../src/math/outlineSegments.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

/** Per bone, how far its chord runs outside the rig's outline, pixels. */
function outsideLengths(rig: Rig): number[] {
  const outline = outlineSegments(rig.mesh);
  const { joints, bones } = rig.skeleton;
  const out: number[] = [];
  for (let k = 0; k < bones.length; k += 2) {
    const [a, b] = [bones[k], bones[k + 1]];
    out.push(lengthOutside(outline, joints[2 * a], joints[2 * a + 1], joints[2 * b], joints[2 * b + 1]));
  }
  return out;
}

/** Bones whose chord runs outside the outline for more than max(2 px, 5 % of their length). */
function leaving(rig: Rig): number {
  const { joints, bones } = rig.skeleton;
  return outsideLengths(rig).filter((outside, i) => {
    const [a, b] = [bones[2 * i], bones[2 * i + 1]];
    return outside > Math.max(2, 0.05 * Math.hypot(joints[2 * b] - joints[2 * a], joints[2 * b + 1] - joints[2 * a + 1]));
  }).length;
}

describe('bones stay inside the shape', () => {
  it('on every drawing and sprite, no bone runs outside the outline (with bend joints, the default)', async () => {
    const figures: string[] = [];
    let paperLeaving = 0;
    for (const [name, path, options] of [
      ...drawingNames.map((n) => [n, drawingPath(n, 'texture.png'), { mask: { method: 'ink' as const } }] as const),
      ...kenneyNames.map((n) => [n, kenneyPath(n), {}] as const),
    ]) {
      const picture = await loadPicture(path);
      const rig = buildRig(picture, options);
      expect(leaving(rig), name).toBe(0);
      const paper = leaving(buildRig(picture, { ...options, skeleton: { bendJoints: false } }));
      paperLeaving += paper;
      if (paper > 0) figures.push(`${name} ${paper}`);
    }
    // The paper's straight bones between ends and branch points (bend joints off) are left as they are.
    console.log(`paper's bones (no bend joints) leaving the shape: ${paperLeaving} (${figures.join(', ')})`);
  });

  it("char4's left leg bends at the hip instead of crossing between the legs", async () => {
    const rig = buildRig(await loadPicture(drawingPath('char4', 'texture.png')), { mask: { method: 'ink' } });
    expect(Math.max(...outsideLengths(rig))).toBeLessThanOrEqual(2);
  });
});
