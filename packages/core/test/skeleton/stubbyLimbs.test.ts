// Named after a bug: bunny1_stand's two stubby feet reach 0.8–1.0 of the reach test's bound (its R comes from the
// junction triangle's edges, which move with the outline's samples), so one foot was pruned and which one turned
// on the sampling (the body's end jumped 62 px under scale ×2). pruneBranches' protrusion test keeps a limb that
// sticks out of the junction's disc by at least 0.35 of its radius.
import { describe, expect, it } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind, type Picture } from '../../src/types.ts';
import { kenneyPath, loadPicture } from '../helpers/loadPicture.ts';
import { paintShapes } from '../helpers/paintShapes.ts';
import { scale2 } from '../pipeline/transformPicture.ts';

/** End joints as [x, y], image pixels. */
function endsOf(picture: Picture, options = {}): [number, number][] {
  const { joints, jointKinds } = buildRig(picture, options).skeleton;
  const out: [number, number][] = [];
  for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) out.push([joints[2 * j], joints[2 * j + 1]]);
  return out;
}

/** A round body of radius 60 with two long ears above and two feet below: `foot` px long, radius `r`, `spread` px off centre. */
const stubbyBody = (foot: number, r: number, spread: number) =>
  paintShapes({
    width: 300,
    height: 330,
    capsules: [[150, 170, 150, 170, 60], [150 - spread, 215, 150 - spread, 215 + foot, r], [150 + spread, 215, 150 + spread, 215 + foot, r], [130, 120, 120, 30, 12], [170, 120, 180, 30, 12]],
  });

describe('short limbs on a wide body', () => {
  it('bunny1_stand gets an end joint on each foot, at ×1 and ×2', async () => {
    const picture = await loadPicture(kenneyPath('bunny1_stand'));
    for (const [scaled, unit] of [[picture, 1], [scale2.apply(picture), 2]] as const) {
      const feet = endsOf(scaled).filter(([, y]) => y / unit > 150);
      expect(feet.length).toBe(2);
      const [left, right] = feet.map(([x]) => x / unit).sort((a, b) => a - b);
      expect(left).toBeLessThan(40);
      expect(right).toBeGreaterThan(80);
    }
  });

  it('generated round bodies keep both feet from 22 px long, which the reach test alone prunes in most', () => {
    let prunedByReachAlone = 0;
    for (const foot of [22, 26, 30]) {
      for (const r of [10, 13, 16]) {
        for (const spread of [25, 35]) {
          const feetOf = (options: object) => endsOf(stubbyBody(foot, r, spread), options).filter(([, y]) => y > 215).length;
          expect(feetOf({}), `foot ${foot}, r ${r}, spread ${spread}`).toBe(2);
          if (feetOf({ skeleton: { minProtrusion: Infinity } }) < 2) prunedByReachAlone++;
        }
      }
    }
    console.log(`reach test alone loses a foot in ${prunedByReachAlone} of 18`);
    expect(prunedByReachAlone).toBeGreaterThanOrEqual(10); // measured: 13 of 18
  });
});
