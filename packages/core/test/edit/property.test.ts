import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applySkeletonEdits } from '../../src/edit/applySkeletonEdits.ts';
import type { SkeletonEdit } from '../../src/edit/skeletonEditsSchema.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { stickRig } from './figures.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { paintShapes } from '../helpers/paintShapes.ts';

const rig = stickRig(0.5);
const s = rig.skeleton;
const jointCount = s.jointKinds.length;

const boneCount = s.bones.length >> 1;
/** A point on a bone of the input skeleton, away from its ends, a little to the side. */
const onBone = fc.tuple(fc.integer({ min: 0, max: boneCount - 1 }), fc.double({ min: 0.15, max: 0.85, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }))
  .map(([k, t, d]): [number, number] => {
    const [ax, ay, bx, by] = [s.joints[2 * s.bones[2 * k]], s.joints[2 * s.bones[2 * k] + 1], s.joints[2 * s.bones[2 * k + 1]], s.joints[2 * s.bones[2 * k + 1] + 1]];
    const l = Math.hypot(bx - ax, by - ay) || 1;
    return [ax + t * (bx - ax) - (d * (by - ay)) / l, ay + t * (by - ay) + (d * (bx - ax)) / l];
  });
/** A point near a joint of the input skeleton, on a bone, or anywhere in the picture: edits hit, miss and collide. */
const point = fc.oneof(
  onBone,
  fc.tuple(fc.integer({ min: 0, max: jointCount - 1 }), fc.double({ min: -6, max: 6, noNaN: true }), fc.double({ min: -6, max: 6, noNaN: true }))
    .map(([j, dx, dy]): [number, number] => [s.joints[2 * j] + dx, s.joints[2 * j + 1] + dy]),
  fc.tuple(fc.double({ min: 0, max: 400, noNaN: true }), fc.double({ min: 0, max: 400, noNaN: true })),
);

const single: fc.Arbitrary<SkeletonEdit[]> = fc.oneof(
  fc.record({ type: fc.constant('moveJoint' as const), at: point, to: point }),
  fc.record({ type: fc.constant('addJoint' as const), at: point }),
  fc.record({ type: fc.constant('removeJoint' as const), at: point }),
  fc.record({ type: fc.constant('mergeBones' as const), at: point }),
  fc.record({ type: fc.constant('setRoot' as const), at: point }),
).map((e) => [e]);
/** A joint added on a bone, then moved, merged away or removed where it was put. */
const added: fc.Arbitrary<SkeletonEdit[]> = fc.tuple(onBone, fc.constantFrom('moveJoint', 'mergeBones', 'removeJoint', 'setRoot'), point).map(([at, type, to]) => [
  { type: 'addJoint', at },
  type === 'moveJoint' ? { type, at, to } : { type: type as 'mergeBones' | 'removeJoint' | 'setRoot', at },
]);
const editList = (maxLength: number) => fc.array(fc.oneof(single, added), { maxLength }).map((groups) => groups.flat());

describe('applySkeletonEdits on random edit lists', () => {
  const tally: Record<SkeletonEdit['type'], number> = { moveJoint: 0, addJoint: 0, removeJoint: 0, mergeBones: 0, setRoot: 0 };
  it('the result always passes checkSkeleton; every edit is either applied or skipped with a reason', () => {
    fc.assert(
      fc.property(editList(10), (edits) => {
        const r = applySkeletonEdits(rig, edits);
        expect(checkSkeleton(r.skeleton, { mesh: rig.mesh })).toEqual([]);
        const seen = [...r.applied, ...r.skipped.map((x) => x.index)].sort((a, b) => a - b);
        expect(seen).toEqual(edits.map((_, i) => i));
        for (const x of r.skipped) expect(x.reason.length).toBeGreaterThan(5);
        for (const i of r.applied) tally[edits[i].type]++;
        if (r.root !== undefined) expect(r.root).toBeLessThan(r.skeleton.jointKinds.length);
        const h = buildBoneHierarchy(r.skeleton, r.root);
        expect(h.order).toHaveLength(r.skeleton.bones.length >> 1);
        pickPart(r.skeleton, rig.mesh, 200, 200);
      }),
      { numRuns: 150, seed: 6 },
    );
    // The lists do exercise every operation, not only the reasons for skipping.
    for (const type of ['moveJoint', 'addJoint', 'removeJoint', 'mergeBones', 'setRoot'] as const) expect(tally[type]).toBeGreaterThan(10);
  });

  it('replay is sequential: applying a list in two parts equals applying it whole (metamorphic)', () => {
    fc.assert(
      fc.property(editList(8), fc.nat(), (edits, cut) => {
        const at = edits.length === 0 ? 0 : cut % (edits.length + 1);
        const whole = applySkeletonEdits(rig, edits);
        const first = applySkeletonEdits(rig, edits.slice(0, at));
        const second = applySkeletonEdits({ ...rig, skeleton: first.skeleton }, edits.slice(at));
        expect(second.skeleton).toEqual(whole.skeleton);
        expect(second.applied.map((i) => i + at)).toEqual(whole.applied.filter((i) => i >= at));
      }),
      { numRuns: 80, seed: 7 },
    );
  });
});

describe('applySkeletonEdits on a skeleton with a loop (an arm on the hip, holes: true)', () => {
  const picture = paintShapes({
    width: 400,
    height: 400,
    capsules: [[200, 70, 200, 70, 38], [200, 110, 200, 250, 34], [196, 140, 110, 200, 12], [110, 200, 176, 248, 12], [200, 140, 340, 190, 14], [190, 240, 130, 370, 16], [210, 240, 270, 370, 16]],
  });
  const looped = buildRig(picture, { holes: true });
  const ls = looped.skeleton;
  const loopPoint = fc.oneof(
    fc.tuple(fc.integer({ min: 0, max: ls.jointKinds.length - 1 }), fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }))
      .map(([j, dx, dy]): [number, number] => [ls.joints[2 * j] + dx, ls.joints[2 * j + 1] + dy]),
    fc.tuple(fc.double({ min: 60, max: 340, noNaN: true }), fc.double({ min: 40, max: 380, noNaN: true })),
  );
  const loopEdit: fc.Arbitrary<SkeletonEdit> = fc.oneof(
    fc.record({ type: fc.constant('moveJoint' as const), at: loopPoint, to: loopPoint }),
    fc.record({ type: fc.constant('addJoint' as const), at: loopPoint }),
    fc.record({ type: fc.constant('removeJoint' as const), at: loopPoint }),
    fc.record({ type: fc.constant('mergeBones' as const), at: loopPoint }),
  );

  it('the loop is kept sound: cycles allowed, connected, and the hierarchy cuts it', () => {
    expect(ls.bones.length / 2 - ls.jointKinds.length + 1).toBe(1);
    fc.assert(
      fc.property(fc.array(loopEdit, { maxLength: 12 }), (edits) => {
        const r = applySkeletonEdits(looped, edits);
        expect(checkSkeleton(r.skeleton, { mesh: looped.mesh, allowCycles: true })).toEqual([]);
        const h = buildBoneHierarchy(r.skeleton, r.root);
        expect(h.order).toHaveLength(r.skeleton.bones.length >> 1);
      }),
      { numRuns: 80, seed: 8 },
    );
  });
});
