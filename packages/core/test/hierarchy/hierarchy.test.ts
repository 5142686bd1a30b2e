import { describe, it, expect, beforeAll } from 'vitest';
import fc from 'fast-check';
import { buildBoneHierarchy, type BoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { pickedBone } from '../../src/hierarchy/pickedBone.ts';
import { turnPickedPart } from '../../src/hierarchy/turnPickedPart.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { JointKind, type Skeleton } from '../../src/types.ts';
import { loadCharacter, type Character } from '../skin/characters.ts';

/** A stick figure: hips 0 (branch), chest 1 (branch), head 2, hands 4 via elbows 3/5, feet 7/9 via knees 6/8. */
function stickSkeleton(): Skeleton {
  const joints = new Float64Array([50, 60, 50, 30, 50, 10, 30, 35, 10, 40, 70, 35, 90, 40, 40, 80, 35, 100, 60, 80, 65, 100]);
  const kinds = [1, 1, 0, 2, 0, 2, 0, 2, 0, 2, 0];
  // joints: 0 hips, 1 chest, 2 head, 3 l-elbow, 4 l-hand, 5 r-elbow, 6 r-hand, 7 l-knee, 8 l-foot, 9 r-knee, 10 r-foot
  const bones = new Uint32Array([0, 1, 1, 2, 1, 3, 3, 4, 5, 1, 5, 6, 0, 7, 8, 7, 0, 9, 9, 10]);
  return {
    joints,
    jointKinds: Uint8Array.from(kinds),
    jointTriangles: new Int32Array(11).fill(-1),
    bones,
    bonePaths: new Uint32Array(0),
    bonePathStarts: new Uint32Array(11),
  };
}

function expectTree(h: BoneHierarchy, skeleton: Skeleton): void {
  const jointCount = skeleton.joints.length / 2;
  for (let j = 0; j < jointCount; j++) {
    // Walking up from any joint reaches the root in fewer steps than there are joints.
    let k = j;
    let steps = 0;
    while (k !== h.root && steps <= jointCount) {
      k = h.jointParent[k];
      steps++;
    }
    expect(k).toBe(h.root);
  }
  expect(h.jointParent[h.root]).toBe(-1);
  const placed = new Set<number>();
  for (const b of h.order) {
    const p = h.boneParent[b];
    expect(p < 0 ? h.boneHead[b] === h.root : placed.has(p) && h.boneTail[p] === h.boneHead[b]).toBe(true);
    const [a, c] = [skeleton.bones[2 * b], skeleton.bones[2 * b + 1]];
    expect([h.boneHead[b], h.boneTail[b]].sort()).toEqual([a, c].sort());
    expect(h.jointParent[h.boneTail[b]]).toBe(h.boneHead[b]);
    placed.add(b);
  }
  expect(placed.size).toBe(skeleton.bones.length / 2);
}

const rotate = (x: number, y: number, cx: number, cy: number, a: number) => [cx + Math.cos(a) * (x - cx) - Math.sin(a) * (y - cy), cy + Math.sin(a) * (x - cx) + Math.cos(a) * (y - cy)];

describe('buildBoneHierarchy', () => {
  const skeleton = stickSkeleton();

  it('roots a stick figure at its most central branch point and makes a tree', () => {
    const h = buildBoneHierarchy(skeleton);
    expect(skeleton.jointKinds[h.root]).toBe(JointKind.branch);
    // Hips: farthest end (a hand) ≈ 30 + 28 + 20.6; chest: farthest (a foot) ≈ 30 + 22.4 + 20.6, a bit more.
    expect(h.root).toBe(0);
    expectTree(h, skeleton);
    expect(h.boneHead[3]).toBe(3); // the forearm turns about the elbow
    expect(h.boneParent[3]).toBe(2);
  });

  it('accepts another root and rejects a bad one or bones not connected to the root', () => {
    const h = buildBoneHierarchy(skeleton, 4);
    expect(h.root).toBe(4);
    expectTree(h, skeleton);
    expect(() => buildBoneHierarchy(skeleton, 11)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    const apart = {
      ...skeleton,
      joints: new Float64Array([...skeleton.joints, 200, 200, 220, 200]),
      jointKinds: Uint8Array.from([...skeleton.jointKinds, 0, 0]),
      bones: new Uint32Array([...skeleton.bones, 11, 12]),
    };
    expect(() => buildBoneHierarchy(apart)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
  });
});

describe('poseSkeleton', () => {
  const skeleton = stickSkeleton();
  const h = buildBoneHierarchy(skeleton);
  const rest = skeleton.joints;

  it('zero angles give the rest joints and identity transforms', () => {
    const { joints, transforms } = poseSkeleton(h, rest, { angles: new Float64Array(10) });
    for (let i = 0; i < rest.length; i++) expect(joints[i]).toBeCloseTo(rest[i], 12);
    for (let k = 0; k < 11; k++) expect(Array.from(transforms.subarray(6 * k, 6 * k + 6)).map((x) => +x.toFixed(12))).toEqual([1, 0, 0, 1, 0, 0]);
  });

  it('turning the upper arm carries forearm and hand about the shoulder; +π/2 is clockwise on screen', () => {
    const angles = new Float64Array(10);
    angles[2] = Math.PI / 2; // chest → left elbow
    const { joints } = poseSkeleton(h, rest, { angles });
    for (const j of [3, 4]) {
      const [x, y] = rotate(rest[2 * j], rest[2 * j + 1], rest[2], rest[3], Math.PI / 2);
      expect(joints[2 * j]).toBeCloseTo(x, 9);
      expect(joints[2 * j + 1]).toBeCloseTo(y, 9);
    }
    // The elbow was left of and below the chest; clockwise by 90° puts it above (smaller y).
    expect(joints[7]).toBeLessThan(rest[3]);
    for (const j of [0, 1, 2, 5, 6, 7, 8, 9, 10]) expect([joints[2 * j], joints[2 * j + 1]]).toEqual([rest[2 * j], rest[2 * j + 1]]);
  });

  it('property: every bone keeps its length, and a bone turns by the sum of its chain of angles', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), { minLength: 10, maxLength: 10 }), (list) => {
        const angles = Float64Array.from(list);
        const { joints, transforms } = poseSkeleton(h, rest, { angles });
        for (let k = 0; k < 10; k++) {
          const [a, b] = [h.boneHead[k], h.boneTail[k]];
          const restLength = Math.hypot(rest[2 * b] - rest[2 * a], rest[2 * b + 1] - rest[2 * a + 1]);
          expect(Math.hypot(joints[2 * b] - joints[2 * a], joints[2 * b + 1] - joints[2 * a + 1])).toBeCloseTo(restLength, 9);
          let sum = 0;
          for (let q = k; q >= 0; q = h.boneParent[q]) sum += angles[q];
          const turned = Math.atan2(transforms[6 * k + 1], transforms[6 * k]);
          expect(Math.abs(Math.atan2(Math.sin(turned - sum), Math.cos(turned - sum)))).toBeLessThan(1e-9);
        }
      }),
      { numRuns: 100 },
    );
  });
});

describe('pickedBone and turnPickedPart on a drawing', () => {
  let c: Character;
  beforeAll(async () => {
    c = await loadCharacter('char4');
  });

  it('a click near a limb end turns that bone about its head; a click on the root side re-roots locally', () => {
    const { skeleton, mesh } = c.rig;
    const h = c.hierarchy;
    const rest = skeleton.joints;
    const zero = { angles: new Float64Array(h.boneHead.length) };
    const seen = new Set<boolean>();
    for (let k = 0; k < h.boneHead.length; k++) {
      const [a, b] = [h.boneHead[k], h.boneTail[k]];
      for (const f of [0.2, 0.8]) {
        const part = pickPart(skeleton, mesh, rest[2 * a] + f * (rest[2 * b] - rest[2 * a]), rest[2 * a + 1] + f * (rest[2 * b + 1] - rest[2 * a + 1]));
        if (part.bone !== k) continue;
        const { reversed } = pickedBone(h, part);
        expect(reversed).toBe(part.pivotJoint === b);
        seen.add(reversed);
        const posed = poseSkeleton(h, rest, turnPickedPart(h, rest, zero, part, 0.6)).joints;
        const pivot = part.pivotJoint;
        // Everything carried turns about the pivot by 0.6; the pivot itself never moves.
        expect(posed[2 * pivot]).toBeCloseTo(rest[2 * pivot], 9);
        const [tx, ty] = rotate(rest[2 * part.tipJoint], rest[2 * part.tipJoint + 1], rest[2 * pivot], rest[2 * pivot + 1], 0.6);
        expect(posed[2 * part.tipJoint]).toBeCloseTo(tx, 9);
        expect(posed[2 * part.tipJoint + 1]).toBeCloseTo(ty, 9);
        if (reversed) {
          // The pivot's own subtree stays put.
          for (let q = 0; q < h.boneHead.length; q++) {
            if (h.boneHead[q] !== pivot) continue;
            const t = h.boneTail[q];
            expect(posed[2 * t]).toBeCloseTo(rest[2 * t], 9);
            expect(posed[2 * t + 1]).toBeCloseTo(rest[2 * t + 1], 9);
          }
        }
      }
    }
    expect(seen.size).toBe(2); // both cases met
    expectTree(h, skeleton);
  });
});
