import { describe, it, expect, beforeAll } from 'vitest';
import fc from 'fast-check';
import { solveIK } from '../../src/ik/solveIK.ts';
import { limbChain } from '../../src/ik/limbChain.ts';
import { poseSkeleton } from '../../src/hierarchy/poseSkeleton.ts';
import { JointKind } from '../../src/types.ts';
import { loadCharacter, type Character } from '../skin/characters.ts';
import type { BoneHierarchy } from '../../src/hierarchy/buildBoneHierarchy.ts';

function chainLength(h: BoneHierarchy, rest: Float64Array, chain: Uint32Array): number {
  let sum = 0;
  for (const k of chain) sum += Math.hypot(rest[2 * h.boneTail[k]] - rest[2 * h.boneHead[k]], rest[2 * h.boneTail[k] + 1] - rest[2 * h.boneHead[k] + 1]);
  return sum;
}

describe('solveIK (CCD) on the drawings', () => {
  const characters: Character[] = [];
  beforeAll(async () => {
    for (const name of ['char1', 'char3']) characters.push(await loadCharacter(name));
  });

  const ends = (c: Character) => {
    const out: number[] = [];
    for (let j = 0; j < c.rig.skeleton.jointKinds.length; j++) if (c.rig.skeleton.jointKinds[j] === JointKind.end && c.hierarchy.jointBone[j] >= 0) out.push(j);
    return out;
  };

  it('limbChain runs from the limb end up to the nearest branch point', () => {
    for (const c of characters) {
      for (const end of ends(c)) {
        const chain = limbChain(c.hierarchy, end);
        expect(c.hierarchy.boneTail[chain[chain.length - 1]]).toBe(end);
        const base = c.hierarchy.boneHead[chain[0]];
        expect(base === c.hierarchy.root || c.rig.skeleton.jointKinds[base] === JointKind.branch).toBe(true);
        for (let i = 1; i < chain.length; i++) expect(c.hierarchy.boneParent[chain[i]]).toBe(chain[i - 1]);
      }
    }
  });

  // Named after a bug: CCD crawled on char3's arm, still 0.50000000000008 px from this reachable target after its 200
  // sweeps (the property below found it on a fresh clone); damped least squares now finishes the solve.
  it('reaches the target where CCD alone crawled (char3, property counterexample seed -461902046)', () => {
    const c = characters[1];
    const end = ends(c)[(1298004105 >> 1) % ends(c).length];
    const chain = limbChain(c.hierarchy, end);
    const angles = new Float64Array(c.hierarchy.boneHead.length);
    [0.47883106619783405, 0, 0.6810122186314823].forEach((turn, i) => (angles[chain[i]] = turn));
    const goal = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles }).joints;
    const zero = { angles: new Float64Array(angles.length) };
    const { pose, error } = solveIK(c.hierarchy, c.rig.skeleton.joints, zero, end, goal[2 * end], goal[2 * end + 1]);
    const posed = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, pose).joints;
    expect(chain.length).toBe(3);
    expect(Math.hypot(posed[2 * end] - goal[2 * end], posed[2 * end + 1] - goal[2 * end + 1])).toBeLessThanOrEqual(0.05);
    expect(error).toBeLessThanOrEqual(0.05);
  });

  it('property: a reachable target (the end of a random pose of its chain) is reached within 0.5 px', () => {
    fc.assert(
      fc.property(fc.nat(), fc.array(fc.double({ min: -1.2, max: 1.2, noNaN: true }), { minLength: 8, maxLength: 8 }), (pick, turns) => {
        const c = characters[pick % characters.length];
        const list = ends(c);
        const end = list[(pick >> 1) % list.length];
        const chain = limbChain(c.hierarchy, end);
        const angles = new Float64Array(c.hierarchy.boneHead.length);
        chain.forEach((k, i) => (angles[k] = turns[i % turns.length]));
        const goal = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, { angles }).joints;
        const zero = { angles: new Float64Array(angles.length) };
        const { pose, error } = solveIK(c.hierarchy, c.rig.skeleton.joints, zero, end, goal[2 * end], goal[2 * end + 1]);
        const posed = poseSkeleton(c.hierarchy, c.rig.skeleton.joints, pose).joints;
        expect(Math.hypot(posed[2 * end] - goal[2 * end], posed[2 * end + 1] - goal[2 * end + 1])).toBeLessThan(0.5);
        expect(error).toBeLessThan(0.5);
        // Only the chain's bones changed.
        for (let k = 0; k < angles.length; k++) if (!chain.includes(k)) expect(pose.angles[k]).toBe(0);
      }),
      { numRuns: 60 },
    );
  });

  it('an unreachable target: the chain straight, pointing at the target, its end on the line at full length', () => {
    for (const c of characters) {
      const rest = c.rig.skeleton.joints;
      for (const end of ends(c)) {
        const chain = limbChain(c.hierarchy, end);
        const base = c.hierarchy.boneHead[chain[0]];
        const length = chainLength(c.hierarchy, rest, chain);
        const [tx, ty] = [rest[2 * base] + 3 * length, rest[2 * base + 1] - 1.5 * length];
        const { pose } = solveIK(c.hierarchy, rest, { angles: new Float64Array(c.hierarchy.boneHead.length) }, end, tx, ty);
        const posed = poseSkeleton(c.hierarchy, rest, pose).joints;
        const aim = Math.atan2(ty - rest[2 * base + 1], tx - rest[2 * base]);
        for (const k of chain) {
          const [a, b] = [c.hierarchy.boneHead[k], c.hierarchy.boneTail[k]];
          const direction = Math.atan2(posed[2 * b + 1] - posed[2 * a + 1], posed[2 * b] - posed[2 * a]);
          expect(Math.abs(Math.atan2(Math.sin(direction - aim), Math.cos(direction - aim)))).toBeLessThan(1e-6);
        }
        expect(Math.hypot(posed[2 * end] - posed[2 * base], posed[2 * end + 1] - posed[2 * base + 1])).toBeCloseTo(length, 6);
      }
    }
  });

  it('joint limits are respected, and with room to move the target is still reached', () => {
    const c = characters[0];
    const rest = c.rig.skeleton.joints;
    const end = ends(c).find((j) => limbChain(c.hierarchy, j).length >= 2)!;
    const chain = limbChain(c.hierarchy, end);
    const B = c.hierarchy.boneHead.length;
    const limits = new Float64Array(2 * B).fill(NaN);
    for (const k of chain) limits.set([-0.3, 0.3], 2 * k);
    const base = c.hierarchy.boneHead[chain[0]];
    for (const [tx, ty] of [[rest[2 * base] - 400, rest[2 * base + 1]], [rest[2 * base] + 5, rest[2 * base + 1] + 5], [rest[2 * end] + 20, rest[2 * end + 1] - 30]]) {
      const { pose } = solveIK(c.hierarchy, rest, { angles: new Float64Array(B) }, end, tx, ty, { limits });
      for (const k of chain) {
        expect(pose.angles[k]).toBeGreaterThanOrEqual(-0.3);
        expect(pose.angles[k]).toBeLessThanOrEqual(0.3);
      }
    }
    // A target reachable inside the limits (turns of 0.2 each) is reached.
    const angles = new Float64Array(B);
    for (const k of chain) angles[k] = 0.2;
    const goal = poseSkeleton(c.hierarchy, rest, { angles }).joints;
    const { error } = solveIK(c.hierarchy, rest, { angles: new Float64Array(B) }, end, goal[2 * end], goal[2 * end + 1], { limits });
    expect(error).toBeLessThan(0.5);
  });

  it('rejects a non-finite target, the root as end joint, and a limits array of the wrong size', () => {
    const c = characters[0];
    const rest = c.rig.skeleton.joints;
    const zero = { angles: new Float64Array(c.hierarchy.boneHead.length) };
    const end = ends(c)[0];
    expect(() => solveIK(c.hierarchy, rest, zero, end, NaN, 0)).toThrow(expect.objectContaining({ code: 'BAD_COORDINATES' }));
    expect(() => solveIK(c.hierarchy, rest, zero, c.hierarchy.root, 0, 0)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    expect(() => solveIK(c.hierarchy, rest, zero, end, 0, 0, { limits: new Float64Array(3) })).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
  });
});
