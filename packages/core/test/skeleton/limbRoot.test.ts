// Limb-root joints (findLimbRoot via buildSkeleton): a limb hung from a branch point deep in a wide torso gets a
// joint where it leaves the body, so that the paper's pick turns it there.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind, type Skeleton, type TriMesh } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import { drawingNames, drawingPath, loadPicture } from '../helpers/loadPicture.ts';
import { jointsOfKind } from './synthetic.ts';

/** A round torso of radius `torso` centred at (250, 200), two arms of radius `arm` out to x = 250 ± `reach`, two legs. */
function fatFigure(torso: number, arm: number, reach: number) {
  const centre = [250, 200] as const;
  const capsules: Capsule[] = [
    [250, 200, 250, 200, torso],
    [250, 190, 250 + reach, 190, arm],
    [250, 190, 250 - reach, 190, arm],
    [230, 230, 200, 390, 18],
    [270, 230, 300, 390, 18],
  ];
  return { picture: paintShapes({ width: 500, height: 420, capsules }), centre, hands: [[250 + reach, 190], [250 - reach, 190]] as const };
}

/** Farthest distance from (x, y) of a vertex shared by a triangle in `region` and one outside it (the rigid cut). */
function regionBorderRadius(mesh: TriMesh, region: ArrayLike<number>, x: number, y: number): number {
  const state = new Uint8Array(mesh.vertices.length / 2);
  const inside = new Uint8Array(mesh.triangles.length / 3);
  for (let i = 0; i < region.length; i++) inside[region[i]] = 1;
  for (let e = 0; e < mesh.triangles.length; e++) state[mesh.triangles[e]] |= inside[(e / 3) | 0] ? 1 : 2;
  let best = 0;
  for (let v = 0; v < state.length; v++) if (state[v] === 3) best = Math.max(best, Math.hypot(mesh.vertices[2 * v] - x, mesh.vertices[2 * v + 1] - y));
  return best;
}

const at = (s: Skeleton, j: number) => [s.joints[2 * j], s.joints[2 * j + 1]] as const;

describe('limb-root joints', () => {
  const { picture, centre, hands } = fatFigure(80, 14, 220);
  const withRoots = buildRig(picture);
  const without = buildRig(picture, { skeleton: { bendJoints: false } });

  it('a click near a hand turns the arm about its limb root where the arm leaves the torso, not about the branch point inside it', () => {
    const s = withRoots.skeleton;
    expect(checkSkeleton(s, { axis: withRoots.axis })).toEqual([]);
    for (const [hx, hy] of hands) {
      const part = pickPart(s, withRoots.mesh, hx + Math.sign(centre[0] - hx) * 20, hy);
      expect(part.fallback).toBe(false);
      expect(s.jointKinds[part.pivotJoint]).toBe(JointKind.bend);
      const [px, py] = at(s, part.pivotJoint);
      // The torso's edge is 80 px out; the root is the last axis point inside the junction's disc.
      expect(Math.abs(px - centre[0])).toBeGreaterThan(55);
      expect(Math.abs(px - centre[0])).toBeLessThan(85);
      expect(Math.abs(py - 190)).toBeLessThan(8);
      // The pivot's other bone runs from it to a branch point inside the torso.
      const other = [];
      for (let k = 0; k < s.bones.length; k += 2) {
        if (s.bones[k] === part.pivotJoint && s.bones[k + 1] !== part.tipJoint) other.push(s.bones[k + 1]);
        if (s.bones[k + 1] === part.pivotJoint && s.bones[k] !== part.tipJoint) other.push(s.bones[k]);
      }
      expect(other).toHaveLength(1);
      expect(s.jointKinds[other[0]]).toBe(JointKind.branch);
      const [bx, by] = at(s, other[0]);
      expect(Math.hypot(bx - centre[0], by - centre[1])).toBeLessThan(40);
      // The region holds the arm beyond the torso and nothing of the torso's middle.
      for (const t of part.triangles) {
        const [a, b, c] = [0, 1, 2].map((i) => withRoots.mesh.triangles[3 * t + i]);
        const cx = (withRoots.mesh.vertices[2 * a] + withRoots.mesh.vertices[2 * b] + withRoots.mesh.vertices[2 * c]) / 3;
        expect(Math.sign(cx - centre[0])).toBe(Math.sign(hx - centre[0]));
        expect(Math.abs(cx - centre[0])).toBeGreaterThan(40);
      }
    }
  });

  it('bendJoints: false gives the paper\'s bones: the same click pivots at the branch point, and its rigid cut reaches far deeper into the torso', () => {
    const s = without.skeleton;
    expect(jointsOfKind(s, JointKind.bend)).toEqual([]);
    for (const [hx, hy] of hands) {
      const click = [hx + Math.sign(centre[0] - hx) * 20, hy] as const;
      const paper = pickPart(s, without.mesh, click[0], click[1]);
      expect(s.jointKinds[paper.pivotJoint]).toBe(JointKind.branch);
      const root = pickPart(withRoots.skeleton, withRoots.mesh, click[0], click[1]);
      const deep = regionBorderRadius(without.mesh, paper.triangles, ...at(s, paper.pivotJoint));
      const shallow = regionBorderRadius(withRoots.mesh, root.triangles, ...at(withRoots.skeleton, root.pivotJoint));
      // A turn by θ opens the cut by 2 r sin(θ/2): the root's cut is the arm's own half-width or so.
      expect(shallow).toBeLessThan(0.5 * deep);
      expect(shallow).toBeLessThan(3 * 14);
    }
  });

  it('ends and branch points are the same with and without limb roots; on every drawing', async () => {
    for (const name of drawingNames) {
      const rigPicture = await loadPicture(drawingPath(name, 'texture.png'));
      const a = buildRig(rigPicture).skeleton;
      const b = buildRig(rigPicture, { skeleton: { bendJoints: false } }).skeleton;
      expect(jointsOfKind(a, JointKind.end), name).toEqual(jointsOfKind(b, JointKind.end));
      expect(jointsOfKind(a, JointKind.branch), name).toEqual(jointsOfKind(b, JointKind.branch));
    }
  });

  it('property: on random wide-torso figures each arm gets a root within an arm width of where it leaves the torso; thin-torso figures get none', () => {
    fc.assert(
      fc.property(fc.integer({ min: 60, max: 90 }), fc.integer({ min: 8, max: 14 }), (torso, arm) => {
        const { picture: p, centre: c } = fatFigure(torso, arm, 230);
        const s = buildRig(p).skeleton;
        expect(checkSkeleton(s, {})).toEqual([]);
        for (const side of [1, -1]) {
          const part = pickPart(s, buildRig(p).mesh, c[0] + side * 200, 190);
          const [px] = at(s, part.pivotJoint);
          expect(s.jointKinds[part.pivotJoint]).toBe(JointKind.bend);
          expect(Math.abs(Math.abs(px - c[0]) - torso)).toBeLessThan(2 * arm + 8);
        }
      }),
      { numRuns: 6 },
    );
    // A torso hardly wider than its arms: the branch point already sits where the arm leaves, no root.
    const thin = buildRig(fatFigure(20, 14, 200).picture).skeleton;
    expect(jointsOfKind(thin, JointKind.bend).filter(([x, y]) => Math.abs(y - 190) < 10 && Math.abs(x - 250) < 60)).toEqual([]);
  });
});
