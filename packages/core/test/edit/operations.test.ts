import { describe, expect, it } from 'vitest';
import { applySkeletonEdits } from '../../src/edit/applySkeletonEdits.ts';
import { skeletonEditsSchema, type SkeletonEdit } from '../../src/edit/skeletonEditsSchema.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { JointKind, type Skeleton } from '../../src/types.ts';
import { isHoneError } from '../../src/errors.ts';
import { boneBetween, degreeOf, jointAt, jointNearest, pathOf, stickRig } from './figures.ts';

// The stick figure at detail 0.5: left hand at (60, 190) on a straight arm from a shoulder branch near (200, 153),
// hips near (200, 252), right foot near (270, 370), head at (200, 70). The pipeline's finer choices (bend joints,
// a split branch point) are others' to tune, so the joints are found by place and by bone.
const rig = stickRig(0.5);
const s = rig.skeleton;
const leftHand = jointNearest(s, 60, 190);
const armBone = Array.from({ length: s.bones.length >> 1 }, (_, k) => k).find((k) => s.bones[2 * k] === leftHand || s.bones[2 * k + 1] === leftHand)!;
const shoulder = s.bones[2 * armBone] === leftHand ? s.bones[2 * armBone + 1] : s.bones[2 * armBone];
const head = jointNearest(s, 200, 70);
const foot = jointNearest(s, 270, 370);
const legBone = Array.from({ length: s.bones.length >> 1 }, (_, k) => k).find((k) => s.bones[2 * k] === foot || s.bones[2 * k + 1] === foot)!;
const hip = s.bones[2 * legBone] === foot ? s.bones[2 * legBone + 1] : s.bones[2 * legBone];
/** A point 40% of the way from the hip end of the right leg's bone to the foot: a made knee. */
const kneePoint: [number, number] = [0.6 * s.joints[2 * hip] + 0.4 * s.joints[2 * foot], 0.6 * s.joints[2 * hip + 1] + 0.4 * s.joints[2 * foot + 1]];

const sound = (skeleton: Skeleton) => expect(checkSkeleton(skeleton, { mesh: rig.mesh })).toEqual([]);
const joints = (skeleton: Skeleton) => skeleton.jointKinds.length;
const bones = (skeleton: Skeleton) => skeleton.bones.length >> 1;

describe('the figure the operations are pinned on', () => {
  it('has the joints the tests name', () => {
    sound(s);
    expect(s.jointKinds[leftHand]).toBe(JointKind.end);
    expect(s.jointKinds[head]).toBe(JointKind.end);
    expect(s.jointKinds[foot]).toBe(JointKind.end);
    // The arm's bone starts at the shoulder's branch point, or at the arm's limb root (a bend joint where the arm
    // leaves the body, on a bone from that branch point).
    let branch = shoulder;
    for (let k = 0; k < s.bones.length && s.jointKinds[branch] !== JointKind.branch; k += 2) {
      if (s.bones[k] === shoulder && s.bones[k + 1] !== leftHand) branch = s.bones[k + 1];
      if (s.bones[k + 1] === shoulder && s.bones[k] !== leftHand) branch = s.bones[k];
    }
    expect(s.jointKinds[branch]).toBe(JointKind.branch);
    expect(Math.hypot(s.joints[2 * branch] - 200, s.joints[2 * branch + 1] - 153)).toBeLessThan(8);
  });
});

describe('applySkeletonEdits, one operation at a time', () => {
  it('no edits: the very same skeleton', () => {
    const r = applySkeletonEdits(rig, []);
    expect(r.skeleton).toBe(s);
    expect(r).toMatchObject({ root: undefined, applied: [], skipped: [] });
  });

  it('moveJoint moves exactly that joint, gives it the triangle holding it, and the pick follows', () => {
    const [hx, hy] = jointAt(s, leftHand);
    const r = applySkeletonEdits(rig, [{ type: 'moveJoint', at: [hx + 3, hy - 2], to: [hx + 10, hy - 12] }]);
    expect(r.applied).toEqual([0]);
    const e = r.skeleton;
    sound(e);
    for (let i = 0; i < s.joints.length; i++) expect(e.joints[i]).toBe(i === 2 * leftHand ? hx + 10 : i === 2 * leftHand + 1 ? hy - 12 : s.joints[i]);
    expect(Array.from(e.bones)).toEqual(Array.from(s.bones));
    expect(Array.from(e.bonePaths)).toEqual(Array.from(s.bonePaths));
    expect(e.jointTriangles[leftHand]).not.toBe(s.jointTriangles[leftHand]);
    // A click on the arm near the moved hand picks the arm, tip at the moved joint, and its region holds the hand's new triangle.
    const [sx, sy] = jointAt(s, shoulder);
    const part = pickPart(e, rig.mesh, 0.25 * sx + 0.75 * (hx + 10), 0.25 * sy + 0.75 * (hy - 12));
    expect(part.tipJoint).toBe(leftHand);
    expect(Array.from(part.triangles)).toContain(e.jointTriangles[leftHand]);
  });

  it('moveJoint to a place outside the character is skipped', () => {
    const [hx, hy] = jointAt(s, leftHand);
    const r = applySkeletonEdits(rig, [{ type: 'moveJoint', at: [hx, hy], to: [hx, hy - 60] }]);
    expect(r.applied).toEqual([]);
    expect(r.skipped[0].reason).toMatch(/outside the character/);
    expect(r.skeleton).toBe(s);
  });

  it('an edit with no joint within reach is skipped', () => {
    const r = applySkeletonEdits(rig, [{ type: 'removeJoint', at: [130, 165] }]);
    expect(r.skipped).toEqual([{ index: 0, edit: { type: 'removeJoint', at: [130, 165] }, reason: 'no joint near (130, 165)' }]);
  });

  it('addJoint splits the bone at the foot of the perpendicular; the halves share the cut axis vertex', () => {
    const [ax, ay] = jointAt(s, shoulder);
    const [bx, by] = jointAt(s, leftHand);
    const mx = (ax + bx) / 2;
    const my = (ay + by) / 2;
    const r = applySkeletonEdits(rig, [{ type: 'addJoint', at: [mx + 1, my + 4] }]);
    expect(r.applied).toEqual([0]);
    const e = r.skeleton;
    sound(e);
    expect(joints(e)).toBe(joints(s) + 1);
    expect(bones(e)).toBe(bones(s) + 1);
    const n = joints(s);
    expect(e.jointKinds[n]).toBe(JointKind.bend);
    // The new joint is on the straight bone.
    const [nx, ny] = jointAt(e, n);
    expect(Math.abs((bx - ax) * (ny - ay) - (by - ay) * (nx - ax)) / Math.hypot(bx - ax, by - ay)).toBeLessThan(1e-9);
    const first = pathOf(e, armBone);
    const second = pathOf(e, bones(s));
    expect(first[first.length - 1]).toBe(second[0]);
    expect([...first, ...second.slice(1)]).toEqual(pathOf(s, armBone));
    // Clicking the forearm now turns it about the new elbow.
    // Two thirds of the way to the hand: the midpoint would be a tie of the paper's rule (pivot = farther end).
    const part = pickPart(e, rig.mesh, (nx + 2 * bx) / 3, (ny + 2 * by) / 3);
    expect(part.pivotJoint).toBe(n);
    expect(part.tipJoint).toBe(leftHand);
    expect(part.triangles.length).toBeGreaterThan(0);
  });

  it('addJoint right next to a joint is skipped', () => {
    const [bx, by] = jointAt(s, leftHand);
    const r = applySkeletonEdits(rig, [{ type: 'addJoint', at: [bx + 1, by - 0.2] }]);
    expect(r.skipped[0].reason).toMatch(/too near joint/);
  });

  it('removing a joint just added gives back the original skeleton exactly', () => {
    const [ax, ay] = jointAt(s, shoulder);
    const [bx, by] = jointAt(s, leftHand);
    const mid: [number, number] = [(ax + bx) / 2, (ay + by) / 2];
    const r = applySkeletonEdits(rig, [{ type: 'addJoint', at: mid }, { type: 'removeJoint', at: mid }]);
    expect(r.applied).toEqual([0, 1]);
    expect(r.skeleton).toEqual(s);
  });

  it('mergeBones (or removeJoint) at a bend joint joins its two bones back into one, its path whole again', () => {
    for (const type of ['mergeBones', 'removeJoint'] as const) {
      const made = applySkeletonEdits(rig, [{ type: 'addJoint', at: kneePoint }]);
      const knee = joints(s);
      expect(made.skeleton.jointKinds[knee]).toBe(JointKind.bend);
      expect(bones(made.skeleton)).toBe(bones(s) + 1);
      const r = applySkeletonEdits(rig, [{ type: 'addJoint', at: kneePoint }, { type, at: jointAt(made.skeleton, knee) }]);
      expect(r.applied).toEqual([0, 1]);
      sound(r.skeleton);
      expect(r.skeleton).toEqual(s);
      expect(boneBetween(r.skeleton, hip, foot)).toBe(legBone);
    }
  });

  it('mergeBones where the joint is not of degree 2 is skipped', () => {
    const r = applySkeletonEdits(rig, [{ type: 'mergeBones', at: jointAt(s, head) }]);
    expect(r.skipped[0].reason).toBe(`joint ${head} joins 1 bone(s), not 2: there is nothing to merge`);
  });

  it('removeJoint at an end drops the twig; the joint it hung from takes the kind of its new degree', () => {
    const r = applySkeletonEdits(rig, [{ type: 'removeJoint', at: jointAt(s, head) }]);
    expect(r.applied).toEqual([0]);
    const e = r.skeleton;
    sound(e);
    expect(joints(e)).toBe(joints(s) - 1);
    expect(bones(e)).toBe(bones(s) - 1);
    for (let j = 0; j < joints(e); j++) {
      const d = degreeOf(e, j);
      expect(e.jointKinds[j]).toBe(d === 1 ? JointKind.end : d === 2 ? JointKind.bend : JointKind.branch);
    }
    expect(Math.min(...Array.from({ length: joints(e) }, (_, j) => Math.hypot(e.joints[2 * j] - 200, e.joints[2 * j + 1] - 70)))).toBeGreaterThan(50);
  });

  it('removeJoint at a branch point is skipped', () => {
    const r = applySkeletonEdits(rig, [{ type: 'removeJoint', at: jointAt(s, hip) }]);
    expect(r.skipped[0].reason).toBe(`joint ${hip} is a branch point of ${degreeOf(s, hip)} bones: remove the limbs beyond it first`);
  });

  it('setRoot chooses the root; removing a joint with a lower id renumbers it, removing the root forgets it', () => {
    const ends = Array.from(s.jointKinds.keys()).filter((j) => s.jointKinds[j] === JointKind.end);
    const root = Math.max(...ends);
    const lower = Math.min(...ends);
    expect(lower).toBeLessThan(root);
    const r = applySkeletonEdits(rig, [{ type: 'setRoot', at: jointAt(s, root) }]);
    expect(r.root).toBe(root);
    expect(buildBoneHierarchy(r.skeleton, r.root).root).toBe(root);
    const r2 = applySkeletonEdits(rig, [{ type: 'setRoot', at: jointAt(s, root) }, { type: 'removeJoint', at: jointAt(s, lower) }]);
    expect(r2.applied).toEqual([0, 1]);
    expect(r2.root).toBe(root - 1);
    expect(jointAt(r2.skeleton, r2.root!)).toEqual(jointAt(s, root));
    const r3 = applySkeletonEdits(rig, [{ type: 'setRoot', at: jointAt(s, root) }, { type: 'removeJoint', at: jointAt(s, root) }]);
    expect(r3.root).toBeUndefined();
  });

  it('edits refer to the skeleton as the edits before them left it', () => {
    const [hx, hy] = jointAt(s, leftHand);
    const moved: [number, number] = [hx + 10, hy - 12];
    const r = applySkeletonEdits(rig, [{ type: 'moveJoint', at: [hx, hy], to: moved }, { type: 'moveJoint', at: moved, to: [hx, hy] }]);
    expect(r.applied).toEqual([0, 1]);
    expect(r.skeleton.joints).toEqual(s.joints);
  });

  it('an unsound input skeleton is refused with BAD_ARGUMENT', () => {
    const broken = { ...s, jointKinds: s.jointKinds.map(() => JointKind.bend) };
    try {
      applySkeletonEdits({ ...rig, skeleton: broken }, [{ type: 'setRoot', at: [0, 0] }]);
      expect.unreachable();
    } catch (e) {
      expect(isHoneError(e) && e.code).toBe('BAD_ARGUMENT');
    }
  });
});

describe('skeletonEditsSchema', () => {
  it('reads every kind of edit and refuses malformed ones', () => {
    const edits: SkeletonEdit[] = [
      { type: 'moveJoint', at: [1, 2], to: [3, 4] },
      { type: 'addJoint', at: [5, 6] },
      { type: 'removeJoint', at: [7, 8] },
      { type: 'mergeBones', at: [9, 10] },
      { type: 'setRoot', at: [11, 12] },
    ];
    expect(skeletonEditsSchema.parse(JSON.parse(JSON.stringify(edits)))).toEqual(edits);
    expect(skeletonEditsSchema.safeParse([{ type: 'moveJoint', at: [1, 2] }]).success).toBe(false);
    expect(skeletonEditsSchema.safeParse([{ type: 'addJoint', at: [1, 'x'] }]).success).toBe(false);
    expect(skeletonEditsSchema.safeParse([{ type: 'spin', at: [1, 2] }]).success).toBe(false);
    expect(skeletonEditsSchema.safeParse([{ type: 'setRoot', at: [1, Infinity] }]).success).toBe(false);
  });
});
