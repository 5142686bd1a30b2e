// buildBoneHierarchy on skeletons with loops (a skeleton round a hole): the loop is cut, the rest is a tree.
import { describe, it, expect } from 'vitest';
import { buildBoneHierarchy, type BoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import type { Skeleton } from '../../src/types.ts';
import { loadPicture, kenneyPath } from '../helpers/loadPicture.ts';

/** The stick figure of hierarchy.test.ts: hips 0, chest 1, head 2, elbows 3/5, hands 4/6, knees 7/9, feet 8/10. */
function stickSkeleton(extraBones: number[] = []): Skeleton {
  const joints = new Float64Array([50, 60, 50, 30, 50, 10, 30, 35, 10, 40, 70, 35, 90, 40, 40, 80, 35, 100, 60, 80, 65, 100]);
  const kinds = [1, 1, 0, 2, 0, 2, 0, 2, 0, 2, 0];
  const bones = new Uint32Array([0, 1, 1, 2, 1, 3, 3, 4, 5, 1, 5, 6, 0, 7, 8, 7, 0, 9, 9, 10, ...extraBones]);
  return {
    joints,
    jointKinds: Uint8Array.from(kinds),
    jointTriangles: new Int32Array(11).fill(-1),
    bones,
    bonePaths: new Uint32Array(0),
    bonePathStarts: new Uint32Array(bones.length / 2 + 1),
  };
}

/** Tree bones (each its tail's link) reach every joint from the root; the rest are cut bones; returns the cut ones. */
function expectTreeWithCuts(h: BoneHierarchy, skeleton: Skeleton): number[] {
  const jointCount = skeleton.joints.length / 2;
  const boneCount = skeleton.bones.length / 2;
  expect(h.jointParent[h.root]).toBe(-1);
  for (let j = 0; j < jointCount; j++) {
    let k = j;
    let steps = 0;
    while (k !== h.root && steps <= jointCount) {
      expect(h.boneHead[h.jointBone[k]]).toBe(h.jointParent[k]);
      k = h.jointParent[k];
      steps++;
    }
    expect(k).toBe(h.root);
  }
  expect(new Set(h.order).size).toBe(boneCount);
  const placed = new Set<number>();
  const cut: number[] = [];
  for (const b of h.order) {
    const p = h.boneParent[b];
    expect(p < 0 ? h.boneHead[b] === h.root : placed.has(p) && h.boneTail[p] === h.boneHead[b]).toBe(true);
    expect([h.boneHead[b], h.boneTail[b]].sort()).toEqual([skeleton.bones[2 * b], skeleton.bones[2 * b + 1]].sort());
    if (h.jointBone[h.boneTail[b]] !== b) cut.push(b);
    placed.add(b);
  }
  // A tree over J joints has J − 1 bones: every other bone closes one loop.
  expect(cut.length).toBe(boneCount - (jointCount - 1));
  return cut;
}

describe('buildBoneHierarchy on a skeleton with loops', () => {
  it('hands joined (a loop chest–arms): rooted as before, the joining bone is cut, tree bones as before', () => {
    const tree = buildBoneHierarchy(stickSkeleton());
    const looped = stickSkeleton([4, 6]);
    const h = buildBoneHierarchy(looped);
    expect(h.root).toBe(tree.root);
    expect(expectTreeWithCuts(h, looped)).toEqual([10]);
    expect(Array.from(h.jointParent)).toEqual(Array.from(tree.jointParent));
    expect(Array.from(h.jointBone)).toEqual(Array.from(tree.jointBone));
    expect(Array.from(h.order.subarray(0, 10))).toEqual(Array.from(tree.order));
    expect(h.boneHead[10]).toBe(4); // both hands are as far from the chest; the lower id is the head
    expect(h.boneParent[10]).toBe(tree.jointBone[4]);
  });

  it('a loop through the hips and a leg (hand on the knee): cut at the bone farthest from the root round it', () => {
    // Left hand 4 joined to left knee 7: the loop 1–3–4–7–0–1; from the chest the ways meet at bone 4–7.
    const looped = stickSkeleton([4, 7]);
    const h = buildBoneHierarchy(looped);
    const cut = expectTreeWithCuts(h, looped);
    expect(cut).toEqual([10]);
    expect(h.root).toBe(buildBoneHierarchy(stickSkeleton()).root);
  });

  it('posing: turning a cut bone moves no joint; turning the upper arm moves the hand but not the knee it touches', () => {
    const looped = stickSkeleton([4, 7]);
    const h = buildBoneHierarchy(looped);
    const angles = new Float64Array(11);
    angles[10] = 1;
    const still = poseSkeleton(h, looped.joints, { angles });
    expect(Array.from(still.joints)).toEqual(Array.from(looped.joints));
    angles[10] = 0;
    angles[2] = 0.5; // bone 2 = chest → left elbow
    const turned = poseSkeleton(h, looped.joints, { angles }).joints;
    expect(Math.hypot(turned[8] - looped.joints[8], turned[9] - looped.joints[9])).toBeGreaterThan(5);
    expect([turned[14], turned[15]]).toEqual([looped.joints[14], looped.joints[15]]);
  });

  for (const name of ['adventurer_jump', 'player_walk1', 'soldier_walk1']) {
    it(`${name} with holes: its skeleton has a loop; the hierarchy is a tree with one cut bone per loop`, async () => {
      const rig = buildRig(await loadPicture(kenneyPath(name)), { holes: true, openContacts: false });
      const { skeleton } = rig;
      const loops = skeleton.bones.length / 2 - (skeleton.joints.length / 2 - 1);
      expect(loops).toBeGreaterThanOrEqual(1);
      const h = buildBoneHierarchy(skeleton);
      expect(expectTreeWithCuts(h, skeleton).length).toBe(loops);
      // A posed rest pose is the rest pose.
      const posed = poseSkeleton(h, skeleton.joints, { angles: new Float64Array(skeleton.bones.length / 2) });
      for (let i = 0; i < posed.joints.length; i++) expect(posed.joints[i]).toBeCloseTo(skeleton.joints[i], 9);
    });
  }
});
