import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { strokeToContour } from '../../src/stroke/strokeToContour.ts';
import { checkSimplePolygon } from '../../src/check/checkSimplePolygon.ts';
import { signedArea } from '../../src/math/polygonArea.ts';
import { isHoneError } from '../../src/errors.ts';

const stroke = (values: number[]): Float64Array => Float64Array.from(values);

function codeOf(f: () => unknown): string | undefined {
  try {
    f();
  } catch (e) {
    return isHoneError(e) ? e.code : 'not a HoneError';
  }
  return undefined;
}

function circle(cx: number, cy: number, r: number, n: number, dir = 1): number[] {
  const out: number[] = [];
  for (let i = 0; i < n; i++) out.push(cx + r * Math.cos((dir * 2 * Math.PI * i) / n), cy + r * Math.sin((dir * 2 * Math.PI * i) / n));
  return out;
}

function edgeLengths(p: Float64Array): number[] {
  const n = p.length / 2;
  return Array.from({ length: n }, (_, i) => Math.hypot(p[2 * ((i + 1) % n)] - p[2 * i], p[2 * ((i + 1) % n) + 1] - p[2 * i + 1]));
}

/** Area of the points not reachable from far away without crossing the closed polyline, by sampling a grid (brute force). */
function enclosedAreaBySampling(p: number[], step: number): number {
  const n = p.length / 2;
  let area = 0;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    x0 = Math.min(x0, p[2 * i]); x1 = Math.max(x1, p[2 * i]);
    y0 = Math.min(y0, p[2 * i + 1]); y1 = Math.max(y1, p[2 * i + 1]);
  }
  for (let y = y0 + step / 2; y < y1; y += step) {
    for (let x = x0 + step / 2; x < x1; x += step) {
      let wind = 0;
      for (let i = 0; i < n; i++) {
        const ax = p[2 * i], ay = p[2 * i + 1], bx = p[2 * ((i + 1) % n)], by = p[2 * ((i + 1) % n) + 1];
        if (ay <= y && by > y && (bx - ax) * (y - ay) - (x - ax) * (by - ay) > 0) wind++;
        else if (ay > y && by <= y && (bx - ax) * (y - ay) - (x - ax) * (by - ay) < 0) wind--;
      }
      if (wind !== 0) area += step * step;
    }
  }
  return area;
}

describe('strokeToContour: bad strokes', () => {
  it('NaN or infinite coordinates and an odd number of values are BAD_COORDINATES', () => {
    expect(codeOf(() => strokeToContour(stroke([0, 0, 10, NaN, 5, 9])))).toBe('BAD_COORDINATES');
    expect(codeOf(() => strokeToContour(stroke([0, 0, 10, 0, Infinity, 9])))).toBe('BAD_COORDINATES');
    expect(codeOf(() => strokeToContour(stroke([0, 0, 10, 0, 5])))).toBe('BAD_COORDINATES');
  });

  it('fewer than 3 distinct points, or all on one line (no area), are TOO_FEW_POINTS', () => {
    expect(codeOf(() => strokeToContour(stroke([])))).toBe('TOO_FEW_POINTS');
    expect(codeOf(() => strokeToContour(stroke([3, 3, 3, 3, 3, 3, 3, 3])))).toBe('TOO_FEW_POINTS');
    expect(codeOf(() => strokeToContour(stroke([0, 0, 10, 10, 0, 0, 10, 10])))).toBe('TOO_FEW_POINTS');
    expect(codeOf(() => strokeToContour(stroke([0, 0, 1, 1, 2, 2, 7, 7, 3, 3])))).toBe('TOO_FEW_POINTS');
  });

  it('a bad spacing is BAD_ARGUMENT', () => {
    expect(codeOf(() => strokeToContour(stroke([0, 0, 10, 0, 5, 9]), { spacing: 0 }))).toBe('BAD_ARGUMENT');
    expect(codeOf(() => strokeToContour(stroke([0, 0, 10, 0, 5, 9]), { spacing: NaN }))).toBe('BAD_ARGUMENT');
  });
});

describe('strokeToContour: simple strokes', () => {
  it('a triangle is closed and resampled evenly at the given spacing', () => {
    const out = strokeToContour(stroke([0, 0, 100, 0, 50, 80]), { spacing: 2 }).points;
    expect(checkSimplePolygon(out)).toEqual([]);
    const lengths = edgeLengths(out);
    for (const l of lengths) expect(l).toBeLessThanOrEqual(2.05);
    expect(lengths.reduce((s, v) => s + v, 0) / lengths.length).toBeGreaterThan(1.95);
    expect(signedArea(out)).toBeCloseTo(4000, -1);
  });

  it('both drawing directions give the same, positive orientation', () => {
    for (const dir of [1, -1]) {
      const out = strokeToContour(stroke(circle(100, 100, 50, 90, dir))).points;
      expect(checkSimplePolygon(out)).toEqual([]);
      expect(signedArea(out)).toBeGreaterThan(0.98 * Math.PI * 2500);
    }
  });

  it('a stroke whose end is far from its start is closed by a straight segment', () => {
    const out = strokeToContour(stroke([0, 0, 100, 0, 100, 100, 0, 100]), { spacing: 5 }).points;
    expect(signedArea(out)).toBeCloseTo(10000, 6);
    expect(edgeLengths(out).every((l) => Math.abs(l - 5) < 1e-9)).toBe(true);
  });

  it('the default spacing follows the stroke size', () => {
    const small = strokeToContour(stroke(circle(0, 0, 10, 50))).points;
    const large = strokeToContour(stroke(circle(0, 0, 1000, 50))).points;
    expect(Math.max(...edgeLengths(small))).toBeLessThan(0.6);
    expect(Math.max(...edgeLengths(large))).toBeLessThan(4.1);
    expect(large.length).toBeGreaterThan(small.length);
  });
});

describe('strokeToContour: self-crossing strokes are repaired to the outer boundary of their loops', () => {
  it('a figure eight becomes one simple outline covering both lobes', () => {
    const p: number[] = [];
    for (let i = 0; i < 200; i++) {
      const t = (2 * Math.PI * i) / 200;
      p.push(100 + 80 * Math.sin(t), 100 + 40 * Math.sin(2 * t));
    }
    const out = strokeToContour(stroke(p)).points;
    expect(checkSimplePolygon(out)).toEqual([]);
    const expected = enclosedAreaBySampling(p, 0.5);
    expect(Math.abs(signedArea(out) - expected) / expected).toBeLessThan(0.03);
  });

  it('a loop drawn inside another disappears', () => {
    const out = strokeToContour(stroke([...circle(100, 100, 50, 80), ...circle(100, 100, 20, 40)])).points;
    expect(checkSimplePolygon(out)).toEqual([]);
    expect(Math.abs(signedArea(out) - Math.PI * 2500) / (Math.PI * 2500)).toBeLessThan(0.03);
  });

  it('a stroke that retraces part of itself', () => {
    const out = strokeToContour(stroke([0, 0, 100, 0, 100, 50, 0, 50, 50, 50])).points;
    expect(checkSimplePolygon(out)).toEqual([]);
    expect(Math.abs(signedArea(out) - 3750) / 3750).toBeLessThan(0.03);
  });

  it('random scribbles: always a simple, positive outline covering what they enclose (never SELF_CROSSING_STROKE)', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 60 }), { minLength: 6, maxLength: 24 }), (values) => {
        if (values.length % 2) values.pop();
        let out: Float64Array;
        try {
          out = strokeToContour(Float64Array.from(values)).points;
        } catch (e) {
          expect(isHoneError(e) && e.code).toBe('TOO_FEW_POINTS');
          return;
        }
        expect(checkSimplePolygon(out)).toEqual([]);
        expect(signedArea(out)).toBeGreaterThan(0);
        // The repaired outline holds every point of nonzero winding, to within about its resampling.
        expect(signedArea(out)).toBeGreaterThan(0.9 * enclosedAreaBySampling(values, 1) - 30);
      }),
      { numRuns: 120 },
    );
  });
});
