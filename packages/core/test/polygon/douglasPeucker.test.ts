import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { douglasPeuckerAt, douglasPeuckerClosed } from '../../src/polygon/douglasPeuckerClosed.ts';

/** A random closed walk, on the pixel grid or off it. */
const walkArb = fc
  .tuple(fc.array(fc.tuple(fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 }), fc.double({ min: 0, max: 1, noNaN: true })), { minLength: 1, maxLength: 300 }), fc.boolean())
  .map(([steps, grid]) => {
    const points = new Float64Array(2 * steps.length);
    let x = 0;
    let y = 0;
    steps.forEach(([dx, dy, f], i) => {
      x += grid ? dx : dx * f;
      y += grid ? dy : dy * (1 - f);
      points[2 * i] = x;
      points[2 * i + 1] = y;
    });
    return points;
  });

describe('douglasPeuckerAt', () => {
  it('gives what douglasPeuckerClosed gives at any larger tolerance, from one run at a smaller one', () => {
    fc.assert(
      fc.property(walkArb, fc.double({ min: 0, max: 2, noNaN: true }), fc.array(fc.double({ min: 0, max: 8, noNaN: true }), { maxLength: 5 }), (points, tolerance, more) => {
        const strength = new Float64Array(points.length >> 1);
        expect(douglasPeuckerClosed(points, tolerance, strength)).toEqual(douglasPeuckerClosed(points, tolerance));
        for (const t of [tolerance, ...more.map((m) => tolerance + m)]) expect(douglasPeuckerAt(strength, t)).toEqual(douglasPeuckerClosed(points, t));
      }),
      { numRuns: 500 },
    );
  });
});
