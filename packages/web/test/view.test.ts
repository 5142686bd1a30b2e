import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fitView, toImage, toScreen } from '../src/render/view.ts';

describe('view', () => {
  it('fits and centres a picture inside the margin', () => {
    const v = fitView(1000, 600, 500, 500, 20);
    expect(v.scale).toBeCloseTo(560 / 500);
    expect(toScreen(v, 0, 0).y).toBeCloseTo(20);
    expect(toScreen(v, 250, 250)).toEqual({ x: 500, y: 300 });
  });
  it('toImage inverts toScreen', () => {
    fc.assert(fc.property(fc.integer({ min: 100, max: 3000 }), fc.integer({ min: 100, max: 3000 }), fc.double({ min: -5000, max: 5000, noNaN: true }), (w, h, x) => {
      const v = fitView(1200, 800, w, h);
      const p = toImage(v, ...(Object.values(toScreen(v, x, x / 2)) as [number, number]));
      expect(p.x).toBeCloseTo(x, 6);
      expect(p.y).toBeCloseTo(x / 2, 6);
    }));
  });
});
