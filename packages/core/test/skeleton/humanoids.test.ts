// Held-out style check of "one end per limb" on a third family: people in random poses, none tuned on. A head, a
// torso (a capsule 80–140 px long, 40–80 px wide), two arms bent at the elbow (each segment turned up to 60° and the
// forearm up to 80° more) and two legs bent at the knee, spread apart, painted at three scales. Poses where a limb
// touches the head, the torso or another limb beyond its own root are skipped: they close a hole or hide the limb
// (the paper's future work). Expected: exactly five end joints, one in the head and one in each hand and foot
// (within the limb's radius + 3 px of its end). A failure prints the figure, so that it can be replayed.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import { segmentDistance } from '../../src/cuts/segmentDistance.ts';

const limb = fc.record({ r: fc.integer({ min: 7, max: 16 }), first: fc.integer({ min: 50, max: 90 }), second: fc.integer({ min: 45, max: 90 }), turn: fc.integer({ min: -60, max: 60 }), bend: fc.integer({ min: -80, max: 80 }) });
const person = fc.record({
  head: fc.integer({ min: 22, max: 40 }),
  torso: fc.record({ r: fc.integer({ min: 20, max: 40 }), length: fc.integer({ min: 80, max: 140 }) }),
  arms: fc.array(limb, { minLength: 2, maxLength: 2 }),
  legs: fc.array(fc.record({ r: fc.integer({ min: 10, max: 18 }), first: fc.integer({ min: 60, max: 100 }), second: fc.integer({ min: 60, max: 100 }), splay: fc.integer({ min: 8, max: 30 }), bend: fc.integer({ min: -20, max: 30 }) }), { minLength: 2, maxLength: 2 }),
});
type Person = typeof person extends fc.Arbitrary<infer T> ? T : never;

/** Paints the person at `scale`: the picture, its capsules, and each part's expected end [x, y, tolerance]. */
function paint(p: Person, s: number) {
  const radians = Math.PI / 180;
  const [cx, top] = [250 * s, 40 * s];
  const [headR, torsoR] = [p.head * s, p.torso.r * s];
  const neck = top + 2 * headR + 0.8 * torsoR;
  const capsules: Capsule[] = [[cx, top + headR, cx, top + headR, headR], [cx, neck, cx, neck + p.torso.length * s, torsoR]];
  const ends: [number, number, number][] = [[cx, top + headR, headR]];
  const limbs: Capsule[][] = [];
  [-1, 1].forEach((side, i) => {
    const a = p.arms[i];
    const [r, a1] = [a.r * s, a.turn * radians];
    const a2 = a1 + a.bend * radians;
    const [sx, sy] = [cx + side * torsoR * 0.9, neck + 10 * s];
    const [ex, ey] = [sx + side * Math.cos(a1) * a.first * s, sy + Math.sin(a1) * a.first * s];
    const [hx, hy] = [ex + side * Math.cos(a2) * a.second * s, ey + Math.sin(a2) * a.second * s];
    limbs.push([[sx, sy, ex, ey, r], [ex, ey, hx, hy, r]]);
    ends.push([hx, hy, r + 3]);
    const l = p.legs[i];
    const [lr, b1] = [l.r * s, (90 - side * l.splay) * radians];
    const b2 = b1 - side * l.bend * radians;
    const [qx, qy] = [cx + side * torsoR * 0.5, neck + p.torso.length * s];
    const [kx, ky] = [qx + Math.cos(b1) * l.first * s, qy + Math.sin(b1) * l.first * s];
    const [fx, fy] = [kx + Math.cos(b2) * l.second * s, ky + Math.sin(b2) * l.second * s];
    limbs.push([[qx, qy, kx, ky, lr], [kx, ky, fx, fy, lr]]);
    ends.push([fx, fy, lr + 3]);
  });
  for (const l of limbs) capsules.push(...l);
  return { picture: paintShapes({ width: 500 * s, height: 520 * s, capsules }), capsules, limbs, ends, size: [500 * s, 520 * s] };
}

/**
 * True when a limb comes within 3 px of another shape (its upper segment: of another limb or the head; its lower:
 * of anything but its own upper segment), or leaves the picture.
 */
function touches(painted: ReturnType<typeof paint>, s: number): boolean {
  const { capsules, limbs, size } = painted;
  const torso = capsules[1];
  return limbs.some((own) => {
    return own.some((segment, i) => {
      const others = capsules.filter((c) => !own.includes(c) && (i === 1 || c !== torso));
      for (let t = 0; t <= 1; t += 0.05) {
        const [x, y] = [segment[0] + t * (segment[2] - segment[0]), segment[1] + t * (segment[3] - segment[1])];
        if (x < segment[4] || y < segment[4] || x > size[0] - segment[4] || y > size[1] - segment[4]) return true;
        if (others.some((o) => segmentDistance(x, y, o[0], o[1], o[2], o[3]) - o[4] < segment[4] + 3 * s)) return true;
      }
      return false;
    });
  });
}

describe('one end per limb on random people (none tuned on)', () => {
  const cases = [[0.5, 60], [1, 60], [2, 20]] as const;
  for (const [scale, runs] of cases) {
    it(`scale ${scale}: five end joints, in the head, the hands and the feet (${runs} poses tried)`, () => {
      const failures: string[] = [];
      let kept = 0;
      fc.assert(
        fc.property(person, (p) => {
          const painted = paint(p, scale);
          if (touches(painted, scale)) return true;
          kept++;
          const { joints, jointKinds } = buildRig(painted.picture).skeleton;
          const found: [number, number][] = [];
          for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) found.push([joints[2 * j], joints[2 * j + 1]]);
          const missing = painted.ends.filter(([x, y, r]) => !found.some(([u, v]) => Math.hypot(u - x, v - y) <= r));
          if (found.length !== painted.ends.length || missing.length > 0) {
            failures.push(`${JSON.stringify(p)}: ${found.length} ends ${JSON.stringify(found.map(([x, y]) => [Math.round(x), Math.round(y)]))}, ${missing.length} parts without one`);
          }
          return true;
        }),
        { numRuns: runs, seed: 5151 },
      );
      console.log(`people at scale ${scale}: ${kept - failures.length} of ${kept} right (${runs - kept} poses with touching limbs skipped)${failures.map((f) => `\n  ${f}`).join('')}`);
      expect(kept).toBeGreaterThan(runs / 3);
      expect(failures).toEqual([]);
    }, 120_000);
  }
});
