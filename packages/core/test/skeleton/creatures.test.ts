// Held-out style check of "one end per limb": random creatures that no threshold was tuned on. A round body with 2–6
// limbs (each two capsules, bent at the middle, 2.5–6 widths long, 12–32 px wide), limbs at least 40° apart, painted
// at three scales. Expected: an end joint within its radius (+3 px) of every limb's tip, and at most one end joint
// more, inside the body (a round body left with two limbs is a part of its own: the third branch at its junction).
// Every creature of the fixed seed passes; a failure prints the creature, so that it can be replayed.
// Bug found with limbs at fully random angles: a body with two limbs, one short and thin (2.5–2.7 widths long, 12–14
// px wide, on a body 120–134 px wide), had its end joint at the body's centre: with no branch point, the end cap
// search walked back into the body and its big disc outscored the limb's cap (49 of 360 such creatures, before
// `placeEndJoint` measured depth from the body's disc on end-to-end paths). Before pruning measured reach against
// the junction's disc, small bodies also got two end joints 5–10 px apart.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { JointKind } from '../../src/types.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';

interface Limb {
  readonly angle: number;
  readonly r: number;
  readonly length: number;
  readonly bend: number;
}

/** 2–6 limbs spread round the body (even spacing, jittered, so no two are within 40°). */
const creature = fc.record({
  body: fc.integer({ min: 35, max: 70 }),
  start: fc.integer({ min: 0, max: 359 }),
  limbs: fc.array(
    fc.record({ jitter: fc.integer({ min: -10, max: 10 }), r: fc.integer({ min: 6, max: 16 }), length: fc.integer({ min: 25, max: 60 }), bend: fc.integer({ min: -10, max: 10 }) }),
    { minLength: 2, maxLength: 6 },
  ),
});

/** The creature's limbs in degrees and widths (what a failure prints). */
function limbsOf(spec: { start: number; limbs: readonly { jitter: number; r: number; length: number; bend: number }[] }): Limb[] {
  const step = 360 / spec.limbs.length;
  return spec.limbs.map((l, i) => ({ angle: spec.start + i * step + Math.min(step / 2 - 20, Math.abs(l.jitter)) * Math.sign(l.jitter), r: l.r, length: l.length / 10, bend: l.bend / 10 }));
}

/** Paints the creature at `scale` and returns its limb tips [x, y, r] and the body's centre and radius (image pixels). */
function paint(body: number, limbs: readonly Limb[], scale: number) {
  const c = 250 * Math.max(1, scale);
  const capsules: Capsule[] = [[c, c, c, c, body * scale]];
  const tips: [number, number, number][] = [];
  for (const l of limbs) {
    const r = l.r * scale;
    const a = (l.angle * Math.PI) / 180;
    const [x0, y0] = [c + Math.cos(a) * (body * scale - r), c + Math.sin(a) * (body * scale - r)];
    const half = l.length * r;
    const [x1, y1] = [x0 + Math.cos(a) * half, y0 + Math.sin(a) * half];
    const b = a + l.bend * 0.8;
    const [x2, y2] = [x1 + Math.cos(b) * half, y1 + Math.sin(b) * half];
    capsules.push([x0, y0, x1, y1, r], [x1, y1, x2, y2, r]);
    tips.push([x2, y2, r]);
  }
  return { picture: paintShapes({ width: 2 * c, height: 2 * c, capsules }), tips, centre: c, radius: body * scale };
}

describe('one end per limb on random creatures (none tuned on)', () => {
  // [scale, creatures]
  const cases = [[0.4, 80], [1, 60], [2, 25]] as const;
  for (const [scale, runs] of cases) {
    it(`scale ${scale}: every limb tip gets an end joint, at most one more inside the body (${runs} creatures)`, () => {
      const failures: string[] = [];
      fc.assert(
        fc.property(creature, (spec) => {
          const limbs = limbsOf(spec);
          const { picture, tips, centre, radius } = paint(spec.body, limbs, scale);
          const { joints, jointKinds } = buildRig(picture).skeleton;
          const ends: [number, number][] = [];
          for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) ends.push([joints[2 * j], joints[2 * j + 1]]);
          const near = ([u, v]: [number, number], [x, y, r]: [number, number, number]) => Math.hypot(u - x, v - y) <= r + 3;
          const everyTip = tips.every((tip) => ends.some((end) => near(end, tip)));
          const extra = ends.filter((end) => !tips.some((tip) => near(end, tip)));
          const ok = everyTip && extra.length <= 1 && extra.every(([u, v]) => Math.hypot(u - centre, v - centre) < radius);
          if (!ok) failures.push(`${JSON.stringify({ body: spec.body, limbs })}: ${ends.length} ends for ${tips.length} limbs${everyTip ? '' : ', a tip without an end'}${extra.length > 0 ? `, extra ${JSON.stringify(extra.map(([u, v]) => [Math.round(u), Math.round(v)]))}` : ''}`);
          return true;
        }),
        { numRuns: runs, seed: 2026 },
      );
      console.log(`creatures at scale ${scale}: ${runs - failures.length} of ${runs} right${failures.map((f) => `\n  ${f}`).join('')}`);
      expect(failures).toEqual([]);
    }, 120_000);
  }

  // The bug above, as its own property: two limbs on a big round body, one short and thin, at scales 1 and 2.
  const twoLimbs = fc.record({
    body: fc.integer({ min: 50, max: 70 }),
    start: fc.integer({ min: 0, max: 359 }),
    apart: fc.integer({ min: 60, max: 180 }),
    thin: fc.record({ r: fc.integer({ min: 5, max: 8 }), length: fc.integer({ min: 23, max: 32 }), bend: fc.integer({ min: -6, max: 6 }) }),
    other: fc.record({ r: fc.integer({ min: 8, max: 16 }), length: fc.integer({ min: 25, max: 60 }), bend: fc.integer({ min: -10, max: 10 }) }),
  });
  const twoLimbRuns = 40;
  for (const scale of [1, 2]) {
    it(`scale ${scale}: a short thin limb on a big body with one other limb gets its own end joint, not the body's centre (${twoLimbRuns} creatures)`, () => {
      const failures: string[] = [];
      fc.assert(
        fc.property(twoLimbs, (spec) => {
          const limbs: Limb[] = [
            { angle: spec.start, r: spec.thin.r, length: spec.thin.length / 10, bend: spec.thin.bend / 10 },
            { angle: spec.start + spec.apart, r: spec.other.r, length: spec.other.length / 10, bend: spec.other.bend / 10 },
          ];
          const { picture, tips, centre, radius } = paint(spec.body, limbs, scale);
          const { joints, jointKinds } = buildRig(picture).skeleton;
          const ends: [number, number][] = [];
          for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) ends.push([joints[2 * j], joints[2 * j + 1]]);
          // As above: limbs close together make the body a part of its own (one more end, inside it).
          const near = ([u, v]: [number, number], [x, y, r]: [number, number, number]) => Math.hypot(u - x, v - y) <= r + 3;
          const extra = ends.filter((end) => !tips.some((tip) => near(end, tip)));
          const ok = tips.every((tip) => ends.some((end) => near(end, tip))) && extra.length <= 1 && extra.every(([u, v]) => Math.hypot(u - centre, v - centre) < radius);
          if (!ok) failures.push(`${JSON.stringify({ body: spec.body, limbs })}: ends ${JSON.stringify(ends.map(([u, v]) => [Math.round(u), Math.round(v)]))}`);
          return true;
        }),
        { numRuns: twoLimbRuns, seed: 2027 },
      );
      console.log(`two-limb creatures at scale ${scale}: ${twoLimbRuns - failures.length} of ${twoLimbRuns} right${failures.map((f) => `\n  ${f}`).join('')}`);
      expect(failures).toEqual([]);
    }, 120_000);
  }
});
