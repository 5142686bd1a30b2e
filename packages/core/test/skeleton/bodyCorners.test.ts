// Held-out style check that a corner of the body's own outline gets no end joint (`isBodyCorner`), on shapes none
// of the thresholds were set on. A child's drawing of a girl in a triangle dress: head, arms, a dress that widens
// to a straight hem, legs below it. The chordal axis sends a twig into each hem corner that reaches as far out of
// the body's disc as a stubby limb does, so each corner used to get an end joint: 7 ends for 5 parts on 0 of 50
// such figures (a one-off run before the change). Controls: fat stars, whose points are parts though their sides
// are straight too, keep an end on every point; a thick V ends at its two tops, not at its apex.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';

type Point = readonly [number, number];

const arm = fc.record({ r: fc.integer({ min: 6, max: 12 }), length: fc.integer({ min: 60, max: 100 }), angle: fc.integer({ min: -40, max: 50 }) });
const leg = fc.record({ r: fc.integer({ min: 7, max: 13 }), length: fc.integer({ min: 50, max: 90 }), offset: fc.integer({ min: 15, max: 35 }), splay: fc.integer({ min: 0, max: 15 }) });
const girl = fc.record({
  head: fc.integer({ min: 22, max: 36 }),
  shoulder: fc.integer({ min: 12, max: 25 }),
  hem: fc.integer({ min: 60, max: 100 }),
  dress: fc.integer({ min: 110, max: 170 }),
  arms: fc.array(arm, { minLength: 2, maxLength: 2 }),
  legs: fc.array(leg, { minLength: 2, maxLength: 2 }),
});
type Girl = typeof girl extends fc.Arbitrary<infer T> ? T : never;

/** Paints the girl at scale `s`: the picture and each part's expected end [x, y, tolerance]. */
function paintGirl(g: Girl, s: number) {
  const [cx, top, headR] = [250 * s, 30 * s, g.head * s];
  const neck = top + 2 * headR;
  const hemY = neck + g.dress * s;
  const capsules: Capsule[] = [[cx, top + headR, cx, top + headR, headR]];
  const dress: Point[] = [[cx - g.shoulder * s, neck - 4 * s], [cx + g.shoulder * s, neck - 4 * s], [cx + g.hem * s, hemY], [cx - g.hem * s, hemY]];
  const ends: [number, number, number][] = [[cx, top + headR, headR]];
  [-1, 1].forEach((side, i) => {
    const a = g.arms[i];
    const turn = (a.angle * Math.PI) / 180;
    const [sx, sy] = [cx + side * g.shoulder * 1.2 * s, neck + 12 * s];
    const [hx, hy] = [sx + side * Math.cos(turn) * a.length * s, sy + Math.sin(turn) * a.length * s];
    capsules.push([sx, sy, hx, hy, a.r * s]);
    ends.push([hx, hy, a.r * s + 3]);
    const l = g.legs[i];
    const [lx, fx, fy] = [cx + side * l.offset * s, cx + side * (l.offset + l.splay) * s, hemY + l.length * s];
    capsules.push([lx, hemY - 10 * s, fx, fy, l.r * s]);
    ends.push([fx, fy, l.r * s + 3]);
  });
  return { picture: paintShapes({ width: Math.round(500 * s), height: Math.round(hemY + 130 * s), capsules, polygons: [dress] }), ends };
}

function endJoints(picture: ReturnType<typeof paintShapes>): Point[] {
  const { joints, jointKinds } = buildRig(picture).skeleton;
  const found: Point[] = [];
  for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) found.push([joints[2 * j], joints[2 * j + 1]]);
  return found;
}

const rounded = (points: readonly Point[]) => JSON.stringify(points.map(([x, y]) => [Math.round(x), Math.round(y)]));

describe('a corner of the body is no part', () => {
  for (const [scale, runs] of [[0.5, 20], [1, 20], [2, 8]] as const) {
    it(`girls in triangle dresses at scale ${scale}: five end joints, in the head, the hands and the feet (${runs} figures)`, () => {
      const failures: string[] = [];
      fc.assert(
        fc.property(girl, (g) => {
          const { picture, ends } = paintGirl(g, scale);
          const found = endJoints(picture);
          const missing = ends.filter(([x, y, r]) => !found.some(([u, v]) => Math.hypot(u - x, v - y) <= r));
          if (found.length !== ends.length || missing.length > 0) failures.push(`${JSON.stringify(g)}: ${found.length} ends ${rounded(found)}, ${missing.length} parts without one`);
          return true;
        }),
        { numRuns: runs, seed: 2412 },
      );
      console.log(`triangle dresses at scale ${scale}: ${runs - failures.length} of ${runs} right${failures.map((f) => `\n  ${f}`).join('')}`);
      expect(failures).toEqual([]);
    }, 120_000);
  }

  it('fat stars keep an end joint on every point: their straight sides end at the notches, short of where the centre disc touches them', () => {
    const failures: string[] = [];
    fc.assert(
      fc.property(fc.integer({ min: 5, max: 8 }), fc.double({ min: 0.4, max: 0.6, noNaN: true }), fc.integer({ min: 100, max: 160 }), fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), (n, inner, radius, turn) => {
        const corners: Point[] = [];
        for (let i = 0; i < 2 * n; i++) {
          const [a, r] = [turn + (i * Math.PI) / n, i % 2 ? radius * inner : radius];
          corners.push([250 + r * Math.cos(a), 250 + r * Math.sin(a)]);
        }
        const found = endJoints(paintShapes({ width: 500, height: 500, capsules: [], polygons: [corners] }));
        const points = corners.filter((_, i) => i % 2 === 0);
        // Each end lies on its own point: nearer its tip than the point is long.
        const bare = points.filter(([x, y]) => !found.some(([u, v]) => Math.hypot(u - x, v - y) < radius * (1 - inner)));
        if (found.length !== n || bare.length > 0) failures.push(`${n} points, inner ${inner.toFixed(2)}, turn ${turn.toFixed(2)}: ${found.length} ends ${rounded(found)}`);
        return true;
      }),
      { numRuns: 24, seed: 2413 },
    );
    expect(failures).toEqual([]);
  }, 120_000);

  it('a shape that is all corners (a blunt three-pointed star, nearly a triangle) keeps an end in each: no part to keep them off', () => {
    const corners: Point[] = [];
    for (let i = 0; i < 6; i++) {
      const [a, r] = [0.3 + (i * Math.PI) / 3, i % 2 ? 0.7 * 150 : 150];
      corners.push([250 + r * Math.cos(a), 250 + r * Math.sin(a)]);
    }
    expect(endJoints(paintShapes({ width: 500, height: 500, capsules: [], polygons: [corners] }))).toHaveLength(3);
  });

  it('a thick V ends at its two tops, not at its apex', () => {
    const failures: string[] = [];
    fc.assert(
      fc.property(fc.integer({ min: 180, max: 240 }), fc.integer({ min: 35, max: 60 }), (spread, thickness) => {
        const [apexX, apexY, top] = [250, 420, 80];
        const outline: Point[] = [[apexX - spread, top], [apexX - spread + thickness, top], [apexX, apexY - thickness * 1.6], [apexX + spread - thickness, top], [apexX + spread, top], [apexX, apexY]];
        const found = endJoints(paintShapes({ width: 500, height: 460, capsules: [], polygons: [outline] }));
        const tops = found.filter(([, y]) => y < top + thickness);
        if (found.length !== 2 || tops.length !== 2) failures.push(`spread ${spread}, thickness ${thickness}: ${found.length} ends ${rounded(found)}`);
        return true;
      }),
      { numRuns: 12, seed: 2414 },
    );
    expect(failures).toEqual([]);
  }, 120_000);
});
