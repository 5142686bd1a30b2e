// Skeletons of shapes with holes: a loop of bones round each hole, no two bones on the same pair of joints.
import { describe, it, expect } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind, type Skeleton } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';

const cycles = (s: Skeleton) => s.bones.length / 2 - s.jointKinds.length + 1;

function ringCapsules(cx: number, cy: number, r: number, thickness: number, segments = 24): Capsule[] {
  const out: Capsule[] = [];
  for (let i = 0; i < segments; i++) {
    const a = (2 * Math.PI * i) / segments;
    const b = (2 * Math.PI * (i + 1)) / segments;
    out.push([cx + r * Math.cos(a), cy + r * Math.sin(a), cx + r * Math.cos(b), cy + r * Math.sin(b), thickness]);
  }
  return out;
}

function pairs(s: Skeleton): string[] {
  const out: string[] = [];
  for (let k = 0; k < s.bones.length; k += 2) out.push(`${Math.min(s.bones[k], s.bones[k + 1])}-${Math.max(s.bones[k], s.bones[k + 1])}`);
  return out;
}

describe('buildSkeleton with holes', () => {
  it('a ring: three bones of bend joints round the hole (a loop), sound', () => {
    const picture = paintShapes({ width: 300, height: 300, capsules: ringCapsules(150, 150, 90, 14) });
    const rig = buildRig(picture, { holes: true });
    expect(rig.holes).toHaveLength(1);
    expect(checkSkeleton(rig.skeleton, { axis: rig.axis, mesh: rig.mesh, allowCycles: true })).toEqual([]);
    expect(cycles(rig.skeleton)).toBe(1);
    expect(Array.from(rig.skeleton.jointKinds).every((k) => k === JointKind.bend)).toBe(true);
    expect(rig.skeleton.bones.length / 2).toBeGreaterThanOrEqual(3);
    // Every joint lies on the ring's centre line, within its half-thickness.
    for (let j = 0; j < rig.skeleton.joints.length; j += 2) {
      expect(Math.abs(Math.hypot(rig.skeleton.joints[j] - 150, rig.skeleton.joints[j + 1] - 150) - 90)).toBeLessThan(14);
    }
  });

  for (const bendJoints of [true, false]) {
    it(`a ring with a handle (bend joints ${bendJoints ? 'on' : 'off'}): a loop and a limb; the loop's two sides are distinct bones`, () => {
      const capsules = [...ringCapsules(150, 150, 70, 12), [220, 150, 290, 150, 12] as Capsule];
      const rig = buildRig(paintShapes({ width: 300, height: 300, capsules }), { holes: true, skeleton: { bendJoints } });
      expect(checkSkeleton(rig.skeleton, { axis: rig.axis, mesh: rig.mesh, allowCycles: true })).toEqual([]);
      expect(cycles(rig.skeleton)).toBe(1);
      const list = pairs(rig.skeleton);
      expect(new Set(list).size).toBe(list.length);
      expect(Array.from(rig.skeleton.jointKinds).filter((k) => k === JointKind.end)).toHaveLength(1);
      // Without holes the same picture has a tree skeleton.
      expect(cycles(buildRig(paintShapes({ width: 300, height: 300, capsules }), { holes: false }).skeleton)).toBe(0);
    });
  }
});
