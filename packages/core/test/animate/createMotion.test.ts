import { beforeAll, describe, expect, it } from 'vitest';
import { buildRig, type Rig } from '../../src/index.ts';
import { buildBoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';
import { findLimbRoles } from '../../src/animate/findLimbRoles.ts';
import { createMotion, motionNames } from '../../src/animate/createMotion.ts';
import { sampleAnimation } from '../../src/animate/sampleAnimation.ts';
import { buildPuppet } from '../../src/animate/buildPuppet.ts';
import { posePuppet } from '../../src/animate/posePuppet.ts';
import { animationSchema } from '../../src/project/projectSchema.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';
import type { Picture, Skeleton } from '../../src/types.ts';
import { JointKind } from '../../src/types.ts';

const rigs = new Map<string, Rig>();
const pictures = new Map<string, Picture>();

beforeAll(async () => {
  for (const name of drawingNames) pictures.set(name, await loadPicture(drawingPath(name, 'texture.png')));
  for (const name of kenneyNames.slice(0, 6)) pictures.set(name, await loadPicture(kenneyPath(name)));
  for (const [name, picture] of pictures) rigs.set(name, buildRig(picture));
});

const tip = (rig: Rig, j: number) => [rig.skeleton.joints[2 * j], rig.skeleton.joints[2 * j + 1]];

describe('findLimbRoles', () => {
  it('finds head, two arms and two legs on the four drawings', () => {
    for (const name of drawingNames) {
      const rig = rigs.get(name)!;
      const roles = findLimbRoles(rig.skeleton, buildBoneHierarchy(rig.skeleton));
      expect(roles.arms.map((a) => a.side), name).toEqual(['left', 'right']);
      expect(roles.legs, name).toHaveLength(2);
      const rootY = rig.skeleton.joints[2 * roles.root + 1];
      for (const leg of roles.legs) expect(tip(rig, leg.end)[1], name).toBeGreaterThan(rootY);
      // char2's head is a branch point with two sideways pigtails and no end of its own: no head limb.
      if (name === 'char2') expect(roles.missing).toEqual(['head']);
      else expect(tip(rig, roles.head!.end)[1], name).toBeLessThan(rootY);
      // Every limb is used once.
      const ends = [...(roles.head ? [roles.head.end] : []), ...roles.arms.map((l) => l.end), ...roles.legs.map((l) => l.end), ...roles.other.map((l) => l.end)];
      expect(new Set(ends).size, name).toBe(ends.length);
    }
  });

  it("takes char4's head, not its raised hands (which are higher)", () => {
    const rig = rigs.get('char4')!;
    const roles = findLimbRoles(rig.skeleton, buildBoneHierarchy(rig.skeleton));
    const headY = tip(rig, roles.head!.end)[1];
    expect(Math.min(...roles.arms.map((a) => tip(rig, a.end)[1]))).toBeLessThan(headY);
    const [x] = tip(rig, roles.head!.end);
    expect(x).toBeGreaterThan(90); // the head is drawn at x ≈ 125 in the 216 px wide picture
    expect(x).toBeLessThan(150);
  });

  it('mirroring the skeleton swaps the sides and keeps the roles (metamorphic)', () => {
    for (const name of drawingNames) {
      const rig = rigs.get(name)!;
      const joints = Float64Array.from(rig.skeleton.joints, (v, i) => (i % 2 === 0 ? 1000 - v : v));
      const mirrored: Skeleton = { ...rig.skeleton, joints };
      const a = findLimbRoles(rig.skeleton, buildBoneHierarchy(rig.skeleton));
      const b = findLimbRoles(mirrored, buildBoneHierarchy(mirrored));
      expect(b.arms.map((l) => l.end).sort(), name).toEqual(a.arms.map((l) => l.end).sort());
      expect(b.legs.map((l) => l.end).reverse(), name).toEqual(a.legs.map((l) => l.end));
      expect(b.head?.end, name).toBe(a.head?.end);
    }
  });

  it('reports missing roles and the preset substitutes (a stick with no arms)', () => {
    // Root in the middle, one limb up, one down: no arms.
    const skeleton: Skeleton = {
      joints: new Float64Array([50, 50, 50, 10, 50, 95]),
      jointKinds: new Uint8Array([JointKind.branch, JointKind.end, JointKind.end]),
      jointTriangles: new Int32Array([-1, -1, -1]),
      bones: new Uint32Array([0, 1, 0, 2]),
      bonePaths: new Uint32Array(0),
      bonePathStarts: new Uint32Array(3),
    };
    const h = buildBoneHierarchy(skeleton, 0);
    const roles = findLimbRoles(skeleton, h);
    expect(roles.missing).toContain('arms');
    const wave = createMotion('wave', skeleton, h);
    expect(wave.substituted.map((s) => s.role)).toContain('arms');
    expect(wave.animation.figure.length).toBeGreaterThan(0); // the body sways instead
  });
});

describe('createMotion', () => {
  it('makes valid, closed loops over the bones of every character', () => {
    for (const [name, rig] of rigs) {
      const h = buildBoneHierarchy(rig.skeleton);
      for (const motion of motionNames) {
        const { animation } = createMotion(motion, rig.skeleton, h);
        expect(animationSchema.safeParse(animation).success, `${name} ${motion}`).toBe(true);
        expect(animation.boneCount).toBe(h.boneHead.length);
        const start = sampleAnimation(animation, 0);
        const end = sampleAnimation(animation, animation.duration);
        for (let k = 0; k < start.angles.length; k++) expect(Math.cos(end.angles[k] - start.angles[k]), `${name} ${motion}`).toBeCloseTo(1, 9);
        for (let i = 0; i < 6; i++) expect(end.root[i]).toBeCloseTo(start.root[i], 9);
      }
    }
  });

  it('wave moves the waving hand and leaves the feet in place (char1)', () => {
    const rig = rigs.get('char1')!;
    const puppet = buildPuppet(rig, { deformation: 'rigid' });
    const motion = createMotion('wave', rig.skeleton, puppet.hierarchy);
    const arm = motion.roles.arms.find((a) => a.side === 'right')!;
    const a = posePuppet(puppet, sampleAnimation(motion.animation, 0)).joints;
    const b = posePuppet(puppet, sampleAnimation(motion.animation, 0.125)).joints;
    const moved = (j: number) => Math.hypot(a[2 * j] - b[2 * j], a[2 * j + 1] - b[2 * j + 1]);
    expect(moved(arm.end)).toBeGreaterThan(12); // 17 px with the pruned skeleton (the arm's bones are shorter than before)
    for (const leg of motion.roles.legs) expect(moved(leg.end)).toBeLessThan(1e-9);
    // The hand is raised above the shoulder.
    expect(a[2 * arm.end + 1]).toBeLessThan(rig.skeleton.joints[2 * arm.base + 1]);
  });
});
