// Held-out style check of "one end per limb" on a second family that no threshold was tuned on: four-legged animals.
// A long body (a capsule 120–240 px long, 50–90 px thick), four legs hanging from it (14–28 px wide, 60–110 px long,
// pairs at least a leg's width apart), a neck up to a head at the front (an oval 36–64 px tall), a thin tail at the
// back (8–18 px wide, 25–60 px beyond the body), painted at three scales. Expected: exactly six end joints, one in
// each leg's foot (within the leg's radius + 3 px of its end cap's centre), one in the head, one near the tail's
// tip. A failure prints the animal, so that it can be replayed.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import { segmentDistance } from '../../src/cuts/segmentDistance.ts';

/** Shape numbers in tenths or pixels at scale 1 (what a failure prints). */
const animal = fc.record({
  bodyHalfLength: fc.integer({ min: 60, max: 120 }),
  bodyRadius: fc.integer({ min: 25, max: 45 }),
  legRadius: fc.integer({ min: 7, max: 14 }),
  legLength: fc.integer({ min: 60, max: 110 }),
  splay: fc.array(fc.integer({ min: -6, max: 6 }), { minLength: 4, maxLength: 4 }),
  neck: fc.record({ r: fc.integer({ min: 10, max: 18 }), dx: fc.integer({ min: 20, max: 50 }), dy: fc.integer({ min: 40, max: 90 }) }),
  head: fc.record({ r: fc.integer({ min: 18, max: 32 }), dx: fc.integer({ min: 10, max: 40 }), dy: fc.integer({ min: -10, max: 5 }) }),
  tail: fc.record({ r: fc.integer({ min: 4, max: 9 }), length: fc.integer({ min: 25, max: 60 }), rise: fc.integer({ min: -30, max: 40 }) }),
});
type Animal = typeof animal extends fc.Arbitrary<infer T> ? T : never;

/** Paints the animal at `scale`; returns the picture and each part's expected end: a segment [x1, y1, x2, y2] and a tolerance (image pixels). */
function paint(a: Animal, scale: number) {
  const s = scale;
  const [cx, cy] = [250 * s, 180 * s];
  const [bl, br, lr] = [a.bodyHalfLength * s, a.bodyRadius * s, a.legRadius * s];
  const capsules: Capsule[] = [[cx - bl, cy, cx + bl, cy, br]];
  const parts: { name: string; segment: [number, number, number, number]; tolerance: number }[] = [];
  const gap = (3 * lr) / bl + 0.1;
  [-0.9, -0.9 + gap, 0.9 - gap, 0.9].forEach((f, i) => {
    const [x0, y0] = [cx + f * bl, cy + br * 0.5];
    const [x1, y1] = [x0 + a.splay[i] * s, y0 + a.legLength * s];
    capsules.push([x0, y0, x1, y1, lr]);
    parts.push({ name: `leg ${i}`, segment: [x1, y1, x1, y1], tolerance: lr + 3 });
  });
  const [nx, ny] = [cx + bl + a.neck.dx * s, cy - a.neck.dy * s];
  const [hx, hy] = [nx + a.head.dx * s, ny + a.head.dy * s];
  capsules.push([cx + bl * 0.8, cy - br * 0.3, nx, ny, a.neck.r * s], [nx, ny, hx, hy, a.head.r * s]);
  parts.push({ name: 'head', segment: [nx, ny, hx, hy], tolerance: a.head.r * s });
  const [tx, ty] = [cx - bl - br - a.tail.length * s, cy - a.tail.rise * s];
  capsules.push([cx - bl, cy - br * 0.4, tx, ty, a.tail.r * s]);
  parts.push({ name: 'tail', segment: [tx, ty, tx, ty], tolerance: a.tail.r * s + 3 });
  return { picture: paintShapes({ width: 520 * s, height: 400 * s, capsules }), parts };
}

/** Legs that meet the front pair (a body too short for four legs) are no four-legged animal: skipped. */
const fourLegs = (a: Animal) => -0.9 + (3 * a.legRadius) / a.bodyHalfLength + 0.1 + (4 * a.legRadius) / a.bodyHalfLength <= 0.9 - (3 * a.legRadius) / a.bodyHalfLength - 0.1;

describe('one end per limb on random four-legged animals (none tuned on)', () => {
  const cases = [[0.5, 40], [1, 40], [2, 15]] as const;
  for (const [scale, runs] of cases) {
    it(`scale ${scale}: six end joints, one per leg, head and tail (${runs} animals)`, () => {
      const failures: string[] = [];
      let tried = 0;
      fc.assert(
        fc.property(animal.filter(fourLegs), (a) => {
          tried++;
          const { picture, parts } = paint(a, scale);
          const { joints, jointKinds } = buildRig(picture).skeleton;
          const ends: [number, number][] = [];
          for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) ends.push([joints[2 * j], joints[2 * j + 1]]);
          const missing = parts.filter((p) => !ends.some(([x, y]) => segmentDistance(x, y, ...p.segment) <= p.tolerance)).map((p) => p.name);
          if (ends.length !== parts.length || missing.length > 0) {
            failures.push(`${JSON.stringify(a)}: ${ends.length} ends ${JSON.stringify(ends.map(([x, y]) => [Math.round(x), Math.round(y)]))}${missing.length ? `, none in ${missing.join(', ')}` : ''}`);
          }
          return true;
        }),
        { numRuns: runs, seed: 4242 },
      );
      console.log(`animals at scale ${scale}: ${tried - failures.length} of ${tried} right${failures.map((f) => `\n  ${f}`).join('')}`);
      expect(failures).toEqual([]);
    }, 120_000);
  }
});
