// The polygon moves with the shape: canonicalStart picks the same point of an outline however it is traced, so
// simplifyContour gives a translated or quarter-turned mask exactly the translated or turned polygon.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { canonicalStart } from '../../src/polygon/canonicalStart.ts';
import { simplifyContour } from '../../src/polygon/simplifyContour.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import type { Mask } from '../../src/types.ts';
import { kenneyNames } from '../helpers/loadPicture.ts';
import { kenneyMask } from '../contour/kenneyMask.ts';
import { emptyMask, paintDisc, paintRect, rng, rotateMask90, translateMask } from '../contour/shapes.ts';

/** Random connected blobs: a disc with discs and a bar on its rim, so outlines have extremities, concavities and ties. */
const blobArb = fc.record({ seed: fc.nat(), w: fc.integer({ min: 24, max: 80 }) }).map(({ seed, w }) => {
  const r = rng(seed);
  const m = emptyMask(w, w);
  const c = w / 2;
  const radius = 4 + r() * w * 0.2;
  paintDisc(m, c, c, radius);
  for (let k = 0; k < 3; k++) {
    const angle = r() * 2 * Math.PI;
    paintDisc(m, c + 0.9 * radius * Math.cos(angle), c + 0.9 * radius * Math.sin(angle), 2 + r() * w * 0.15);
  }
  const x = Math.floor(c);
  const y = Math.floor(c - 1 - r() * radius * 0.5);
  paintRect(m, x, y, Math.min(w, x + 3 + Math.floor(r() * w * 0.45)), y + 3);
  return m;
});

/** The outer polygon of the mask's main piece. */
const polygonOf = (m: Mask) => simplifyContour(traceContours(m).outer).points;

/** Points of `a` mapped by f, compared with `b` point by point (the same start, the same order): the largest distance. */
function mappedDistance(a: Float64Array, b: Float64Array, f: (x: number, y: number) => [number, number]): number {
  if (a.length !== b.length) return Infinity;
  let worst = 0;
  for (let i = 0; i < a.length; i += 2) {
    const [x, y] = f(a[i], a[i + 1]);
    worst = Math.max(worst, Math.hypot(x - b[i], y - b[i + 1]));
  }
  return worst;
}

describe('canonicalStart', () => {
  it('is the point farthest from the centroid, wherever the outline starts', () => {
    // An L: a corner at the far end of its long arm is farthest from the centroid (3.1, 1.6).
    const points = Float64Array.from([0, 0, 1, 0, 2, 0, 10, 0, 10, 1, 2, 1, 2, 4, 1, 4, 0, 4]);
    const n = points.length / 2;
    for (let s = 0; s < n; s++) {
      const shifted = new Float64Array(points.length);
      for (let i = 0; i < n; i++) shifted.set(points.subarray(2 * ((i + s) % n), 2 * ((i + s) % n) + 2), 2 * i);
      const k = canonicalStart(shifted);
      expect([shifted[2 * k], shifted[2 * k + 1]]).toEqual([10, 0]);
    }
  });

  it('breaks ties by the shape, not by where the outline starts', () => {
    // A 4 × 2 rectangle with extra points at x = 1 on both long sides: (4, 0) and (4, 2) tie as farthest from the
    // centroid; from (4, 2) the next point is nearer the centroid than from (4, 0), so (4, 2)'s sequence is smaller.
    const points = Float64Array.from([0, 0, 1, 0, 4, 0, 4, 2, 1, 2, 0, 2]);
    const n = points.length / 2;
    for (let s = 0; s < n; s++) {
      const shifted = new Float64Array(points.length);
      for (let i = 0; i < n; i++) shifted.set(points.subarray(2 * ((i + s) % n), 2 * ((i + s) % n) + 2), 2 * i);
      const k = canonicalStart(shifted);
      expect([shifted[2 * k], shifted[2 * k + 1]]).toEqual([4, 2]);
    }
    expect(canonicalStart(Float64Array.from([0, 0, 4, 0, 4, 4, 0, 4]))).toBe(0); // four corners alike: the first
    expect(canonicalStart(new Float64Array(0))).toBe(0);
  });
});

describe('simplifyContour moves with the shape', () => {
  it('random blobs turned by 90° or translated give exactly the turned or translated polygon', () => {
    fc.assert(
      fc.property(blobArb, fc.integer({ min: 1, max: 9 }), fc.integer({ min: 0, max: 9 }), (m, dx, dy) => {
        const before = polygonOf(m);
        // rotateMask90: pixel (x, y) goes to (H − 1 − y, x).
        expect(mappedDistance(before, polygonOf(rotateMask90(m)), (x, y) => [m.height - 1 - y, x])).toBe(0);
        const moved = translateMask(m, dx, dy, m.width + dx + 3, m.height + dy + 2);
        expect(mappedDistance(before, polygonOf(moved), (x, y) => [x + dx, y + dy])).toBe(0);
      }),
      { numRuns: 120 },
    );
  });

  it.each(kenneyNames)('kenney %s: the turned sprite gets the turned polygon, point for point', async (name) => {
    const m = await kenneyMask(name);
    let turned = m;
    let map = (x: number, y: number): [number, number] => [x, y];
    for (let k = 0; k < 4; k++) {
      const h = turned.height;
      const previous = map;
      map = (x, y) => {
        const [u, v] = previous(x, y);
        return [h - 1 - v, u];
      };
      turned = rotateMask90(turned);
      expect(mappedDistance(polygonOf(m), polygonOf(turned), map)).toBe(0);
    }
  });
});
