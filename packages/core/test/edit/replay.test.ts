import { describe, expect, it } from 'vitest';
import { applySkeletonEdits, type SkeletonEditResult } from '../../src/edit/applySkeletonEdits.ts';
import type { SkeletonEdit } from '../../src/edit/skeletonEditsSchema.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { labelBoneRegions } from '../../src/skin/labelBoneRegions.ts';
import type { Rig } from '../../src/pipeline/buildRig.ts';
import { degreeOf, drawingRig, jointAt, jointNearest, stickRig } from './figures.ts';
import type { Skeleton } from '../../src/types.ts';

const details = [0.2, 0.5, 0.8] as const;

/** An edit list as the editor records it on the rig at detail 0.5, replayed at every detail. */
function replay(rigs: readonly Rig[], edits: readonly SkeletonEdit[]): SkeletonEditResult[] {
  return rigs.map((rig) => {
    const r = applySkeletonEdits(rig, edits);
    expect(checkSkeleton(r.skeleton, { mesh: rig.mesh })).toEqual([]);
    expect(r.applied.length + r.skipped.length).toBe(edits.length);
    // Everything downstream accepts the edited skeleton: hierarchy, the paper's regions, a pick on every bone.
    const h = buildBoneHierarchy(r.skeleton, r.root);
    expect(labelBoneRegions(rig.mesh, r.skeleton, h)).toHaveLength(rig.mesh.triangles.length / 3);
    for (let k = 0; k < r.skeleton.bones.length >> 1; k++) {
      const [ax, ay] = jointAt(r.skeleton, r.skeleton.bones[2 * k]);
      const [bx, by] = jointAt(r.skeleton, r.skeleton.bones[2 * k + 1]);
      expect(() => pickPart(r.skeleton, rig.mesh, 0.3 * ax + 0.7 * bx, 0.3 * ay + 0.7 * by)).not.toThrow();
    }
    return r;
  });
}

describe('replaying edits at another detail level', () => {
  it('the stick figure: the moved hand, the new elbow and the root survive at 0.2, 0.5 and 0.8; a branch point is never removed', () => {
    const rigs = details.map(stickRig);
    const s = rigs[1].skeleton;
    const hand = jointAt(s, jointNearest(s, 60, 190));
    const to: [number, number] = [hand[0] + 6, hand[1] - 6];
    const hips = jointNearest(s, 200, 252);
    const edits: SkeletonEdit[] = [
      { type: 'moveJoint', at: hand, to },
      { type: 'addJoint', at: [270, 172] }, // the middle of the right arm: a new elbow
      { type: 'moveJoint', at: [270, 172], to: [268, 166] }, // ... raised a little
      { type: 'setRoot', at: jointAt(s, jointNearest(s, 200, 70)) }, // the head
      { type: 'removeJoint', at: jointAt(s, hips) }, // the hips: a branch point
    ];
    expect(s.jointKinds[hips]).toBe(1);
    const results = replay(rigs, edits);
    expect(results.map((r) => r.applied)).toEqual([[0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 2, 3]]);
    for (const r of results) {
      // The hand is where it was put, the new elbow where it was raised to, at every detail.
      expect(jointAt(r.skeleton, jointNearest(r.skeleton, to[0], to[1]))).toEqual(to);
      expect(jointAt(r.skeleton, jointNearest(r.skeleton, 268, 166))).toEqual([268, 166]);
      expect(r.skipped.map((x) => x.index)).toEqual([4]);
      expect(r.skipped[0].reason).toMatch(/branch point/);
      const [rx, ry] = jointAt(r.skeleton, r.root!);
      expect(Math.hypot(rx - 200, ry - 70)).toBeLessThan(10);
    }
  });

  it('an edit on a joint that only one detail level has applies there and is skipped where the joint is missing', async () => {
    const rigs = await Promise.all(details.map(drawingRig));
    const reach = (rig: Rig, j: number) => Math.max(2, 0.5 * widthAt(rig, j));
    // Joints of the 0.8 skeleton with no joint of the 0.2 skeleton within their reach.
    const [coarse, , fine] = rigs;
    const only = Array.from(fine.skeleton.jointKinds.keys()).filter((j) => {
      const [x, y] = jointAt(fine.skeleton, j);
      const k = jointNearest(coarse.skeleton, x, y);
      const [cx, cy] = jointAt(coarse.skeleton, k);
      return Math.hypot(cx - x, cy - y) > Math.max(reach(fine, j), reach(coarse, k));
    });
    expect(only.length).toBeGreaterThan(0);
    const edits: SkeletonEdit[] = only.map((j) => ({ type: 'setRoot', at: jointAt(fine.skeleton, j) }));
    const atFine = applySkeletonEdits(fine, edits);
    const atCoarse = applySkeletonEdits(coarse, edits);
    expect(atFine.applied).toEqual(edits.map((_, i) => i));
    expect(atCoarse.applied).toEqual([]);
    for (const x of atCoarse.skipped) expect(x.reason).toMatch(/^no joint near/);
  });

  it('a shared drawing (char1): all edits apply where recorded; at 0.2 and 0.8 only those whose joint or bone is not found', async () => {
    const rigs = await Promise.all(details.map(drawingRig));
    const s = rigs[1].skeleton;
    // Pick the edits' joints from the skeleton itself: the pipeline's details are others' to tune.
    const ends = Array.from(s.jointKinds.keys()).filter((j) => degreeOf(s, j) === 1);
    const by = (f: (j: number) => number) => ends.reduce((a, b) => (f(b) > f(a) ? b : a));
    const hand = by((j) => s.joints[2 * j]);
    const otherHand = by((j) => -s.joints[2 * j]);
    const foot = by((j) => (j === hand || j === otherHand ? -Infinity : s.joints[2 * j + 1]));
    const neighbour = (j: number) => s.bones[2 * boneOf(s, j)] === j ? s.bones[2 * boneOf(s, j) + 1] : s.bones[2 * boneOf(s, j)];
    const [hx, hy] = jointAt(s, hand);
    const [nx, ny] = jointAt(s, neighbour(hand));
    const to: [number, number] = [hx + 0.2 * (nx - hx), hy + 0.2 * (ny - hy)];
    const [fx, fy] = jointAt(s, foot);
    const [kx, ky] = jointAt(s, neighbour(foot));
    const knee: [number, number] = [0.6 * kx + 0.4 * fx, 0.6 * ky + 0.4 * fy];
    const [ox, oy] = jointAt(s, otherHand);
    const [px, py] = jointAt(s, neighbour(otherHand));
    const edits: SkeletonEdit[] = [
      { type: 'moveJoint', at: [hx, hy], to },
      { type: 'addJoint', at: [(ox + px) / 2, (oy + py) / 2] },
      { type: 'addJoint', at: knee },
      { type: 'mergeBones', at: knee },
      { type: 'removeJoint', at: jointAt(s, foot) },
      { type: 'setRoot', at: jointAt(s, s.jointKinds.indexOf(1)) },
    ];
    const results = replay(rigs, edits);
    expect(results[1].applied).toEqual([0, 1, 2, 3, 4, 5]);
    for (const r of results) {
      for (const x of r.skipped) expect(x.reason).toMatch(/^no (joint|bone) near|nothing to merge|too near joint|outside the character/);
      if (r.applied.includes(0)) expect(jointAt(r.skeleton, jointNearest(r.skeleton, to[0], to[1]))).toEqual(to);
    }
    console.log('char1 applied at 0.2 / 0.5 / 0.8:', JSON.stringify(results.map((r) => r.applied)), JSON.stringify(results.map((r) => r.skipped.map((x) => x.reason))));
  });
});

/** The (first) bone at joint j. */
function boneOf(s: Skeleton, j: number): number {
  for (let k = 0; k < s.bones.length >> 1; k++) if (s.bones[2 * k] === j || s.bones[2 * k + 1] === j) return k;
  return -1;
}

/** The widest axis vertex at joint j's bone ends (what `applySkeletonEdits` measures reach by). */
function widthAt(rig: Rig, j: number): number {
  const s = rig.skeleton;
  let width = 0;
  for (let k = 0; k < s.bones.length >> 1; k++) {
    if (s.bones[2 * k] === j) width = Math.max(width, rig.axis.vertexWidths[s.bonePaths[s.bonePathStarts[k]]]);
    if (s.bones[2 * k + 1] === j) width = Math.max(width, rig.axis.vertexWidths[s.bonePaths[s.bonePathStarts[k + 1] - 1]]);
  }
  return width;
}
