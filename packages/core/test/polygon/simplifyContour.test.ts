import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { simplifyContour } from '../../src/polygon/simplifyContour.ts';
import { findEdgeConflicts } from '../../src/polygon/findEdgeConflicts.ts';
import { separateRepeatedPoints } from '../../src/polygon/separateRepeatedPoints.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import { checkSimplePolygon } from '../../src/check/checkSimplePolygon.ts';
import { signedArea } from '../../src/math/polygonArea.ts';
import type { Contour, Mask } from '../../src/types.ts';
import { drawingNames, drawingPath, kenneyNames, loadMask } from '../helpers/loadPicture.ts';
import { kenneyMask } from '../contour/kenneyMask.ts';
import {
  bigSilhouette, diagonalBridge, emptyMask, hausdorffOneWay, maskFromRows, neckedDiscs, paintDisc, paintRect, rng,
} from '../contour/shapes.ts';

/** The invariants every simplified polygon must keep. */
function expectGoodPolygon(input: Contour, detail = 0.5, areaTolerance = 0.04): Float64Array {
  const out = simplifyContour(input, { detail }).points;
  expect(checkSimplePolygon(out)).toEqual([]);
  const a0 = signedArea(input.points);
  const a1 = signedArea(out);
  expect(Math.sign(a1)).toBe(Math.sign(a0));
  expect(Math.abs(a1 - a0) / Math.abs(a0)).toBeLessThan(areaTolerance);
  return out;
}

function edgeLengths(p: Float64Array): number[] {
  const n = p.length / 2;
  return Array.from({ length: n }, (_, i) => Math.hypot(p[2 * ((i + 1) % n)] - p[2 * i], p[2 * ((i + 1) % n) + 1] - p[2 * i + 1]));
}

describe('simplifyContour on generated shapes', () => {
  it('a disc: simple, same area within 1%, equal edges, positive orientation', () => {
    const { outer } = traceContours(paintDisc(emptyMask(200, 200), 100, 100, 80));
    const out = expectGoodPolygon(outer, 0.5, 0.01);
    const lengths = edgeLengths(out);
    const mean = lengths.reduce((s, v) => s + v, 0) / lengths.length;
    for (const l of lengths) expect(Math.abs(l - mean) / mean).toBeLessThan(0.1);
    expect(signedArea(out)).toBeGreaterThan(0);
    expect(hausdorffOneWay(outer.points, out)).toBeLessThan(1.5);
  });

  it('holes keep their negative orientation', () => {
    const m = paintDisc(paintRect(emptyMask(60, 60), 5, 5, 55, 55), 30, 30, 12, 0);
    const { holes } = traceContours(m);
    expect(holes.length).toBe(1);
    const out = expectGoodPolygon(holes[0], 0.5, 0.06);
    expect(signedArea(out)).toBeLessThan(0);
  });

  it.each([1, 3, 8])('two discs with a 1-pixel neck %i px long become a simple polygon', (length) => {
    for (const detail of [0, 0.5, 1]) expectGoodPolygon(traceContours(neckedDiscs(length)).outer, detail, 0.06);
  });

  it('two squares touching diagonally become a simple polygon', () => {
    // 10-pixel squares: the coarse setting's 1-pixel smoothing tolerance moves their sides most.
    for (const detail of [0, 0.5, 1]) expectGoodPolygon(traceContours(diagonalBridge()).outer, detail, detail === 0 ? 0.08 : 0.04);
  });

  it('1-pixel spurs, an X and a cross of thin lines on a body', () => {
    const m = paintDisc(emptyMask(80, 80), 40, 40, 15);
    paintRect(m, 0, 40, 80, 41);
    paintRect(m, 40, 0, 41, 80);
    for (let k = 0; k < 20; k++) m.data[(5 + k) * 80 + 5 + k] = 1;
    for (const detail of [0, 0.5, 1]) {
      const out = simplifyContour(traceContours(m).outer, { detail }).points;
      expect(checkSimplePolygon(out)).toEqual([]);
    }
    const x = maskFromRows(['#...#', '.#.#.', '..#..', '.#.#.', '#...#']);
    expect(checkSimplePolygon(separateRepeatedPoints(traceContours(x).outer.points))).toEqual([]);
  });

  it('detail drives the edge length: 0 is coarser than 0.5, which is coarser than 1', () => {
    const { outer } = traceContours(paintDisc(emptyMask(300, 300), 150, 150, 120));
    const counts = [0, 0.5, 1].map((d) => simplifyContour(outer, { detail: d }).points.length);
    expect(counts[0]).toBeLessThan(counts[1]);
    expect(counts[1]).toBeLessThan(counts[2]);
  });

  it('rejects degenerate contours and bad options with the documented codes', () => {
    const code = (f: () => unknown): string | undefined => {
      try {
        f();
      } catch (e) {
        return (e as { code?: string }).code;
      }
      return undefined;
    };
    expect(code(() => simplifyContour({ points: new Float64Array([3, 3]) }))).toBe('TOO_FEW_POINTS');
    expect(code(() => simplifyContour({ points: new Float64Array([0, 0, 1, 0]) }))).toBe('TOO_FEW_POINTS');
    expect(code(() => simplifyContour(traceContours(maskFromRows(['#####'])).outer))).toBe('TOO_FEW_POINTS');
    expect(code(() => simplifyContour({ points: new Float64Array([0, 0, 1, NaN, 0, 1]) }))).toBe('BAD_COORDINATES');
    expect(code(() => simplifyContour({ points: new Float64Array([0, 0, 4, 0, 0, 4]) }, { detail: 2 }))).toBe('BAD_ARGUMENT');
  });

  it('a tiny hole (one background pixel) still gives a triangle or more', () => {
    const { holes } = traceContours(maskFromRows(['###', '#.#', '###']));
    const out = simplifyContour(holes[0]).points;
    expect(out.length / 2).toBeGreaterThanOrEqual(3);
    expect(checkSimplePolygon(out)).toEqual([]);
    expect(signedArea(out)).toBeLessThan(0);
  });
});

/** Random blobs with thin parts: discs joined by 1-pixel lines, random specks. */
const thinBlobArb = fc.record({ seed: fc.nat(), w: fc.integer({ min: 20, max: 70 }) }).map(({ seed, w }) => {
  const r = rng(seed);
  const m = emptyMask(w, w);
  const discs = 1 + Math.floor(r() * 4);
  let px = w / 2;
  let py = w / 2;
  for (let k = 0; k < discs; k++) {
    const x = r() * w;
    const y = r() * w;
    paintDisc(m, x, y, 2 + r() * w * 0.2);
    // A 1-pixel line from the previous disc: necks and spurs.
    const steps = Math.ceil(Math.hypot(x - px, y - py));
    for (let s = 0; s <= steps; s++) {
      const qx = Math.round(px + ((x - px) * s) / steps);
      const qy = Math.round(py + ((y - py) * s) / steps);
      if (qx >= 0 && qy >= 0 && qx < w && qy < w) m.data[qy * w + qx] = 1;
    }
    px = x;
    py = y;
  }
  for (let k = 0; k < 10; k++) m.data[Math.floor(r() * w * w)] ^= 1;
  return m;
});

function hasArea(m: Mask): boolean {
  return Math.abs(signedArea(traceContours(m).outer.points)) >= 4;
}

describe('simplifyContour: properties', () => {
  it('random thin-limbed blobs: simple, same orientation, area kept, holes too', () => {
    fc.assert(
      fc.property(thinBlobArb.filter(hasArea), fc.constantFrom(0, 0.25, 0.5, 0.75, 1), (m, detail) => {
        const { outer, holes } = traceContours(m);
        const out = simplifyContour(outer, { detail }).points;
        expect(checkSimplePolygon(out)).toEqual([]);
        expect(signedArea(out)).toBeGreaterThan(0);
        const a0 = signedArea(outer.points);
        // 1-pixel lines have no area in the traced polygon but become slivers, and small blobs lose
        // relatively more to corner cutting: allow a pixel² per traced point on top of 6%.
        expect(Math.abs(signedArea(out) - a0)).toBeLessThan(0.06 * a0 + outer.points.length / 2);
        for (const hole of holes) {
          const h = simplifyContour(hole, { detail }).points;
          expect(checkSimplePolygon(h)).toEqual([]);
          expect(signedArea(h)).toBeLessThan(0);
        }
      }),
      { numRuns: 150 },
    );
  });

  it('findEdgeConflicts agrees with the brute-force checkSimplePolygon on random polygons', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 6 }), { minLength: 6, maxLength: 16 }), (coords) => {
        if (coords.length % 2) coords.pop();
        const p = Float64Array.from(coords);
        expect(findEdgeConflicts(p).length === 0).toBe(checkSimplePolygon(p).length === 0);
      }),
      { numRuns: 500 },
    );
  });
});

describe('simplifyContour on real pictures', () => {
  it.each(kenneyNames)('kenney %s', async (name) => {
    const mask = await kenneyMask(name);
    const { outer, holes } = traceContours(mask);
    const out = expectGoodPolygon(outer);
    // The holes are tiny (8–20 traced points): check their shape, not a percentage of area.
    for (const hole of holes) {
      const h = simplifyContour(hole).points;
      expect(checkSimplePolygon(h)).toEqual([]);
      expect(signedArea(h)).toBeLessThan(0);
      expect(hausdorffOneWay(hole.points, h)).toBeLessThan(1.5);
    }
    // Sprites are 34–200 px with limbs 6–10 px wide: the edges stay short.
    const lengths = edgeLengths(out);
    expect(Math.max(...lengths)).toBeLessThan(5);
  });

  it.each(drawingNames)('drawing %s', async (name) => {
    const mask: Mask = await loadMask(drawingPath(name, 'mask.png'));
    const out = expectGoodPolygon(traceContours(mask).outer);
    // No cap in pixels (it would break scale ×2): the edges follow the scheme's min(√A / 28, w / 3), w = 2A / P
    // the mean width, here measured on the result (8.7–13.9 px on these drawings).
    const lengths = edgeLengths(out);
    const area = Math.abs(signedArea(out));
    const perimeter = lengths.reduce((a, b) => a + b, 0);
    const wanted = Math.min(Math.sqrt(area) / 28, (2 * area) / perimeter / 3);
    expect(Math.max(...lengths)).toBeLessThanOrEqual(1.1 * wanted);
    expect(perimeter / lengths.length).toBeGreaterThan(0.9 * wanted);
  });

  it.each(drawingNames)('drawing %s scaled ×2 gives the polygon of the same relative sampling', async (name) => {
    const mask: Mask = await loadMask(drawingPath(name, 'mask.png'));
    const one = simplifyContour(traceContours(mask).outer).points;
    const two = simplifyContour(traceContours(scaleMask2(mask)).outer).points;
    // As many points within 3 % (an 8 px cap on the edge length gave twice as many at ×2; Douglas–Peucker at the
    // pixel tolerance alone, 6–8 % more). The area is four times, plus a band of 0.25 px (of the original) along the
    // outline: the traced outline runs through the outer pixels' centres, half a pixel in, which is 0.25 px at ×2.
    expect(Math.abs(two.length / one.length - 1)).toBeLessThan(0.03);
    const area = signedArea(one);
    const band = (0.25 * (perimeterOf(one) + perimeterOf(two) / 2)) / 2;
    expect(Math.abs(signedArea(two) / 4 - area - band) / area).toBeLessThan(0.01); // 0.006 at most (char2)
  });
});

// Speed is measured by `npm run bench` (scripts/bench.ts), not by a timed test.
describe('simplifyContour: a 1024×1024 silhouette', () => {
  it('gives a simple polygon', () => {
    const { outer } = traceContours(bigSilhouette());
    expect(checkSimplePolygon(simplifyContour(outer).points)).toEqual([]);
  });
});

function perimeterOf(points: Float64Array): number {
  return edgeLengths(points).reduce((a, b) => a + b, 0);
}

/** The mask with every pixel made 2 × 2. */
function scaleMask2(mask: Mask): Mask {
  const width = 2 * mask.width;
  const data = new Uint8Array(width * 2 * mask.height);
  for (let y = 0; y < 2 * mask.height; y++) for (let x = 0; x < width; x++) data[y * width + x] = mask.data[(y >> 1) * mask.width + (x >> 1)];
  return { width, height: 2 * mask.height, data };
}
