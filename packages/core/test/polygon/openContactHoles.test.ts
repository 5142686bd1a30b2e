// Opening the small holes where two parts touch (`openContactHoles`, `RigOptions.openContacts`, on by default). On the three shared
// sprites with a hole (a hand pressed against a leg, a raised hand against the head) the skeleton loops round the
// hole and the hand is a bend joint on the loop, not an end; opened, the skeleton is a tree and the hand is an end.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import sharp from 'sharp';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { openContactHoles } from '../../src/polygon/openContactHoles.ts';
import { checkSimplePolygon } from '../../src/check/checkSimplePolygon.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { signedArea } from '../../src/math/polygonArea.ts';
import { JointKind } from '../../src/types.ts';
import { loadPicture, kenneyPath } from '../helpers/loadPicture.ts';
import { paintShapes } from '../helpers/paintShapes.ts';

const ends = (rig: ReturnType<typeof buildRig>) => {
  const { joints, jointKinds } = rig.skeleton;
  const out: [number, number][] = [];
  for (let j = 0; j < jointKinds.length; j++) if (jointKinds[j] === JointKind.end) out.push([joints[2 * j], joints[2 * j + 1]]);
  return out;
};

/**
 * The joined polygon's area is the shape's (outer minus hole) minus a sliver along the bridge: more than nothing, and
 * less than the bridge's length (plus its two ends) times twice its 2 px width.
 */
function expectSliverLost(outer: { points: Float64Array }, hole: { points: Float64Array }, joined: { points: Float64Array }, bridge: Float64Array) {
  const lost = signedArea(outer.points) + signedArea(hole.points) - signedArea(joined.points);
  expect(lost).toBeGreaterThan(0);
  expect(lost).toBeLessThan(4 * (Math.hypot(bridge[2] - bridge[0], bridge[3] - bridge[1]) + 4));
}

describe('openContactHoles', () => {
  // The hand each sprite lost to the loop, image pixels (read off the sprites), and the ends it has with the hole kept.
  const sprites = [
    { name: 'player_walk1', hand: [11, 88], kept: 3 },
    { name: 'soldier_walk1', hand: [11, 88], kept: 3 },
    { name: 'adventurer_jump', hand: [68, 37], kept: 3 },
  ] as const;
  for (const { name, hand, kept } of sprites) {
    it(`${name}: the hole is opened at the contact; the skeleton is a tree with an end joint on the hand`, async () => {
      const picture = await loadPicture(kenneyPath(name));
      const before = buildRig(picture, { openContacts: false });
      const after = buildRig(picture);
      expect(before.holes).toHaveLength(1);
      expect(ends(before)).toHaveLength(kept);
      expect(ends(before).some(([x, y]) => Math.hypot(x - hand[0], y - hand[1]) <= 8)).toBe(false);
      expect(after.holes).toHaveLength(0);
      expect(checkSimplePolygon(after.polygon.points)).toEqual([]);
      expect(checkTriMesh(after.mesh, after.polygon, [])).toEqual([]);
      // The joined polygon covers the shape minus the hole and the bridge's sliver (the outline keeps its shape).
      const [bridge] = openContactHoles(before.polygon, before.holes).bridges;
      expect(Array.from(after.polygon.points)).toEqual(Array.from(openContactHoles(before.polygon, before.holes).polygon.points));
      expectSliverLost(before.polygon, before.holes[0], after.polygon, bridge);
      expect(before.contacts).toBeUndefined();
      expect(after.contacts!.map((c) => Array.from(c))).toEqual([Array.from(bridge)]);
      expect(checkSkeleton(after.skeleton, { axis: after.axis, mesh: after.mesh })).toEqual([]);
      expect(after.skeleton.bones.length / 2).toBe(after.skeleton.jointKinds.length - 1);
      expect(ends(after).length).toBeGreaterThan(kept);
      expect(ends(after).some(([x, y]) => Math.hypot(x - hand[0], y - hand[1]) <= 8)).toBe(true);
    });
  }

  it('the three sprites open their contact at every detail level of the polygon (0, 0.25, 0.5, 0.75, 1)', async () => {
    for (const { name } of sprites) {
      const picture = await loadPicture(kenneyPath(name));
      for (const detail of [0, 0.25, 0.5, 0.75, 1]) {
        const rig = buildRig(picture, { detail });
        expect([name, detail, rig.holes.length, rig.contacts?.length]).toEqual([name, detail, 0, 1]);
        expect(rig.skeleton.bones.length / 2, `${name} at detail ${detail}`).toBe(rig.skeleton.jointKinds.length - 1);
      }
    }
  });

  it('keeps a hole that is no contact: a small hole near a convex outline (no notch) and an arm on the hip (over 1 % of the shape)', () => {
    // A disc with a small hole (an eye, 0.3 % of the disc) 10 px inside its rim: near enough for a bridge, but the rim has no notch.
    const disc = paintShapes({ width: 200, height: 200, capsules: [[100, 100, 100, 100, 80]] });
    for (let y = 0; y < 200; y++) for (let x = 0; x < 200; x++) if (Math.hypot(x - 100, y - 34) <= 4) disc.data.set([255, 255, 255, 255], 4 * (y * 200 + x));
    expect(buildRig(disc, { openContacts: false }).holes).toHaveLength(1);
    expect(buildRig(disc).holes).toHaveLength(1);
    // A body with an arm bent to the hip: the hole between arm and body is large.
    const akimbo = paintShapes({ width: 300, height: 300, capsules: [[150, 60, 150, 60, 30], [150, 90, 150, 220, 35], [180, 110, 240, 150, 9], [240, 150, 182, 190, 9]] });
    const rig = buildRig(akimbo);
    expect(rig.holes).toHaveLength(1);
  });

  it('a pattern of small holes (a perforated body, more than eight) is no set of contacts: every hole is kept', () => {
    // A disc with 24 spokes (notches all round) and a grid of 3 × 3 px holes, some beside the notches.
    const capsules: [number, number, number, number, number][] = [[300, 300, 300, 300, 200]];
    for (let a = 0; a < 24; a++) capsules.push([300, 300, 300 + 260 * Math.cos((a * Math.PI) / 12), 300 + 260 * Math.sin((a * Math.PI) / 12), 12]);
    const picture = paintShapes({ width: 600, height: 600, capsules });
    for (let y = 110; y < 490; y += 14) {
      for (let x = 110; x < 490; x += 14) {
        if (Math.hypot(x - 300, y - 300) > 190) continue;
        for (let dy = 0; dy < 3; dy++) for (let dx = 0; dx < 3; dx++) picture.data.set([255, 255, 255, 255], 4 * ((y + dy) * 600 + x + dx));
      }
    }
    const kept = buildRig(picture, { openContacts: false }).holes.length;
    expect(kept).toBeGreaterThan(500);
    expect(buildRig(picture).holes).toHaveLength(kept);
  });

  /**
   * Property: a small ring of `sides` vertices (`sides` and its radius drawn from the ranges) beside a notch of a random
   * star is joined into a simple polygon the CDT tiles exactly, or left as a hole; returns how many of 200 were joined.
   */
  function joinedStars(sides: [number, number], size: [number, number], seed: number): number {
    let opened = 0;
    fc.assert(
      fc.property(
        fc.integer({ min: 4, max: 9 }), fc.double({ min: 0.45, max: 0.8, noNaN: true }), fc.double({ min: 0, max: 6.28, noNaN: true }),
        fc.double({ min: 0.15, max: 0.6, noNaN: true }), fc.integer({ min: sides[0], max: sides[1] }), fc.double({ min: size[0], max: size[1], noNaN: true }),
        (points, inner, turn, depth, sides, size) => {
          // A star about (200, 200), radius 150, its edges cut into 2.5 px steps as the pipeline resamples a polygon;
          // a notch at angle `turn`; a small ring `depth` of the way in from it.
          const corners: [number, number][] = [];
          for (let i = 0; i < 2 * points; i++) {
            const [a, r] = [turn + (i * Math.PI) / points, i % 2 ? 150 : 150 * inner];
            corners.push([200 + r * Math.cos(a), 200 + r * Math.sin(a)]);
          }
          const outer: number[] = [];
          corners.forEach(([x0, y0], i) => {
            const [x1, y1] = corners[(i + 1) % corners.length];
            const steps = Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 2.5);
            for (let k = 0; k < steps; k++) outer.push(x0 + ((x1 - x0) * k) / steps, y0 + ((y1 - y0) * k) / steps);
          });
          const [cx, cy] = [200 + 150 * inner * (1 - depth) * Math.cos(turn), 200 + 150 * inner * (1 - depth) * Math.sin(turn)];
          const hole: number[] = [];
          for (let k = sides - 1; k >= 0; k--) hole.push(cx + size * Math.cos((2 * Math.PI * k) / sides), cy + size * Math.sin((2 * Math.PI * k) / sides));
          const polygon = { points: Float64Array.from(outer) };
          const ring = { points: Float64Array.from(hole) };
          expect(signedArea(polygon.points)).toBeGreaterThan(0);
          expect(signedArea(ring.points)).toBeLessThan(0);
          const result = openContactHoles(polygon, [ring]);
          expect(result.holes.length + result.bridges.length).toBe(1);
          if (result.bridges.length === 0) {
            expect(result.polygon).toBe(polygon);
            return;
          }
          opened++;
          expect(checkSimplePolygon(result.polygon.points)).toEqual([]);
          expectSliverLost(polygon, ring, result.polygon, result.bridges[0]);
          expect(checkTriMesh(triangulatePolygon(result.polygon), result.polygon)).toEqual([]);
        },
      ),
      { numRuns: 200, seed },
    );
    return opened;
  }

  it('property: a small hole beside a notch of a random star is joined into a simple polygon the CDT tiles exactly', () => {
    // Most stars open their hole (the notch is the nearest outline); the rest are skipped by the bridge bound.
    expect(joinedStars([3, 7], [2, 6], 2415)).toBeGreaterThan(100);
  });

  // Two bugs met turning the sprites by sharp, which blends their edge. A small hole traced off a turned sprite has its
  // vertices a pixel apart, closer than the bridge is wide: the bridge's copies of its vertex landed beyond the next
  // vertex, every try crossed the hole's own edges, and the hole stayed (soldier_walk1 at 25°: the arm and the leg round
  // it became a loop, 2 ends instead of 4). Now the hole's vertices nearer the bridge's vertex than its width are left
  // out. And the blended notch turned 28° only, under the 30° asked (soldier_walk1 and player_walk1 at 40°): now 25°.
  it('the sprites with a contact, turned 25°, 30° and 40° by an image editor, open it too and keep their ends', async () => {
    for (const { name } of sprites) {
      const upright = ends(buildRig(await loadPicture(kenneyPath(name)))).length;
      for (const degrees of [25, 30, 40]) {
        const { data, info } = await sharp(kenneyPath(name)).rotate(degrees, { background: { r: 0, g: 0, b: 0, alpha: 0 } }).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
        const rig = buildRig({ width: info.width, height: info.height, data: new Uint8Array(data) });
        expect(checkSimplePolygon(rig.polygon.points), `${name} at ${degrees}°`).toEqual([]);
        expect(rig.holes, `${name} at ${degrees}°: holes`).toHaveLength(0);
        // adventurer_jump's tuft of hair is an end at some turns and not at others (the pipeline test's sweep).
        if (name !== 'adventurer_jump') expect(ends(rig), `${name} at ${degrees}°: end joints`).toHaveLength(upright);
      }
    }
  });

  it('property: a small hole whose vertices lie closer than the bridge is wide is joined into a simple polygon too', () => {
    // 161 of 200 are joined today; before thinAround, rings this dense mostly stayed holes.
    expect(joinedStars([12, 24], [2, 4], 2416)).toBeGreaterThan(100);
  });

  it('leaves the polygon, the very same object, as it is when no hole qualifies (a square has no notch)', () => {
    const polygon = { points: Float64Array.of(0, 0, 100, 0, 100, 100, 0, 100) };
    // Clockwise on screen is positive; holes run the other way.
    const hole = { points: Float64Array.of(40, 40, 40, 60, 60, 60, 60, 40) };
    const result = openContactHoles(polygon, [hole]);
    expect(result.polygon).toBe(polygon);
    expect(result.holes).toEqual([hole]);
    expect(result.bridges).toEqual([]);
  });
});
