import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { traceContours } from '../../src/contour/traceContours.ts';
import { traceContour } from '../../src/contour/traceContour.ts';
import { checkContour } from '../../src/check/checkContour.ts';
import { checkHoleContour } from '../../src/check/checkHoleContour.ts';
import { signedArea } from '../../src/math/polygonArea.ts';
import { isHoneError } from '../../src/errors.ts';
import type { Mask } from '../../src/types.ts';
import {
  bigSilhouette, diagonalBridge, emptyMask, maskFromRows, neckedDiscs, paintDisc, paintRect, rotateMask90, translateMask,
} from './shapes.ts';

const pts = (c: { points: Float64Array }): number[] => Array.from(c.points);

/** Every contour of the mask passes the brute-force checks. */
function expectValid(mask: Mask): ReturnType<typeof traceContours> {
  const set = traceContours(mask);
  expect(checkContour(mask, set.outer)).toEqual([]);
  for (const hole of set.holes) expect(checkHoleContour(mask, hole)).toEqual([]);
  return set;
}

describe('traceContours: exact point sequences on tiny masks', () => {
  it('a 2×2 square, clockwise on screen from its top-left pixel', () => {
    const set = expectValid(maskFromRows(['##', '##']));
    expect(pts(set.outer)).toEqual([0, 0, 1, 0, 1, 1, 0, 1]);
    expect(signedArea(set.outer.points)).toBe(1);
    expect(set.holes).toEqual([]);
  });

  it('a single pixel gives a 1-point contour', () => {
    const set = expectValid(maskFromRows(['...', '.#.', '...']));
    expect(pts(set.outer)).toEqual([1, 1]);
  });

  it('a 3×3 ring: outer square and a diamond hole of opposite orientation', () => {
    const set = expectValid(maskFromRows(['###', '#.#', '###']));
    expect(pts(set.outer)).toEqual([0, 0, 1, 0, 2, 0, 2, 1, 2, 2, 1, 2, 0, 2, 0, 1]);
    expect(set.holes.map(pts)).toEqual([[1, 0, 0, 1, 1, 2, 2, 1]]);
    expect(signedArea(set.holes[0].points)).toBe(-2);
  });

  it('a 1-pixel-wide L is walked out and back (hand-traced)', () => {
    const set = expectValid(maskFromRows(['#..', '#..', '###']));
    expect(pts(set.outer)).toEqual([0, 0, 0, 1, 1, 2, 2, 2, 1, 2, 0, 2, 0, 1]);
  });

  it('an X passes its centre pixel once per arm and stops only when entered the first way (Jacob)', () => {
    const set = expectValid(maskFromRows(['#...#', '.#.#.', '..#..', '.#.#.', '#...#']));
    const centre = pts(set.outer).filter((v, i, a) => i % 2 === 0 && v === 2 && a[i + 1] === 2).length;
    // Four arms: the walk comes back through the centre between each pair of them.
    expect(centre).toBe(4);
    expect(set.outer.points.length / 2).toBe(16);
  });
});

describe('traceContours: borders, necks, pieces, holes', () => {
  it('an all-foreground mask traces the picture border', () => {
    const m = paintRect(emptyMask(5, 4), 0, 0, 5, 4);
    const set = expectValid(m);
    expect(set.outer.points.length / 2).toBe(14);
    expect(signedArea(set.outer.points)).toBe(12);
  });

  it('shapes touching each border trace like any other', () => {
    for (const [x0, y0, x1, y1] of [[0, 3, 6, 9], [4, 0, 9, 6], [6, 4, 12, 10], [3, 6, 8, 12], [0, 0, 12, 12]]) {
      const m = paintDisc(paintRect(emptyMask(12, 12), x0, y0, x1, y1), 6, 6, 3);
      expectValid(m);
    }
  });

  it('a 1-pixel neck is passed twice', () => {
    const m = neckedDiscs(3);
    const set = expectValid(m);
    const p = set.outer.points;
    const neck = [] as number[];
    for (let i = 0; i < p.length; i += 2) if (p[i + 1] === 15 && p[i] >= 27 && p[i] <= 35) neck.push(p[i]);
    for (const x of [28, 29, 30, 31, 32, 33]) expect(neck.filter((v) => v === x).length).toBe(2);
  });

  it('two squares joined only diagonally are one piece', () => {
    const set = expectValid(diagonalBridge());
    expect(signedArea(set.outer.points)).toBeGreaterThan(150);
  });

  it('keeps the largest piece by pixel count', () => {
    const m = paintRect(paintRect(emptyMask(20, 10), 0, 0, 3, 3), 8, 2, 16, 9);
    const set = expectValid(m);
    expect(pts(set.outer).slice(0, 2)).toEqual([8, 2]);
  });

  it('finds every hole, including one closed only by a diagonal step, and ignores islands', () => {
    const m = maskFromRows([
      '###########.....',
      '#..#......#..#..',
      '#..#.###..#.#.#.',
      '####.#.#..#..#..',
      '#....###..#.....',
      '#.........#.....',
      '###########.....',
    ]);
    const set = expectValid(m);
    // The left box and the room around the island; the island's and the diamond's holes are not the piece's.
    expect(set.holes.length).toBe(2);
    expect(set.holes.map((h) => pts(h).slice(0, 2))).toEqual([[1, 0], [4, 0]]);
    const diag = expectValid(maskFromRows(['.#.', '#.#', '.#.']));
    expect(diag.holes.length).toBe(1);
  });

  it('the main piece inside another piece’s hole: the hole around it is not its hole', () => {
    const m = paintRect(paintRect(paintRect(emptyMask(30, 30), 0, 0, 30, 30), 1, 1, 29, 29, 0), 3, 3, 27, 27);
    paintRect(m, 10, 10, 14, 14, 0);
    const set = expectValid(m);
    expect(pts(set.outer).slice(0, 2)).toEqual([3, 3]);
    expect(set.holes.length).toBe(1);
  });

  it('rejects a mask with no foreground and bad start pixels', () => {
    expect(() => traceContours(emptyMask(4, 4))).toThrow(expect.objectContaining({ code: 'NO_FOREGROUND' }));
    const m = maskFromRows(['##', '##']);
    for (const [x, y, e] of [[5, 5, 0], [0, 0, 6], [0, 0, 1], [1, 1, 0]]) {
      try {
        traceContour(m, x, y, e);
        expect.unreachable();
      } catch (err) {
        expect(isHoneError(err) && err.code).toBe('BAD_ARGUMENT');
      }
    }
  });
});

/** Random blobs: a few discs and rectangles, some carved out, on a small grid. */
const blobArb = fc
  .record({
    w: fc.integer({ min: 4, max: 28 }),
    h: fc.integer({ min: 4, max: 28 }),
    shapes: fc.array(
      fc.record({ x: fc.double({ min: 0, max: 1, noNaN: true }), y: fc.double({ min: 0, max: 1, noNaN: true }), r: fc.double({ min: 0.5, max: 8, noNaN: true }), rect: fc.boolean(), carve: fc.boolean() }),
      { minLength: 1, maxLength: 7 },
    ),
    noise: fc.array(fc.nat(), { maxLength: 30 }),
  })
  .map(({ w, h, shapes, noise }) => {
    const m = emptyMask(w, h);
    shapes.forEach((s, k) => {
      const value = s.carve && k > 0 ? 0 : 1;
      if (s.rect) paintRect(m, Math.round(s.x * w - s.r), Math.round(s.y * h - s.r / 2), Math.round(s.x * w + s.r), Math.round(s.y * h + s.r / 2), value);
      else paintDisc(m, s.x * w, s.y * h, s.r, value);
    });
    for (const k of noise) m.data[k % (w * h)] ^= 1;
    return m;
  })
  .filter((m) => m.data.some((v) => v === 1));

/** Pixels not reached from the border by a 4-connected flood over non-piece pixels (the filled piece). */
function filledCount(mask: Mask, inPieceStart: [number, number]): number {
  const { width: w, height: h, data } = mask;
  const piece = new Uint8Array(w * h);
  const stack = [inPieceStart[1] * w + inPieceStart[0]];
  piece[stack[0]] = 1;
  while (stack.length) {
    const p = stack.pop()!;
    const x = p % w, y = (p - x) / w;
    for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
      const qx = x + dx, qy = y + dy, q = qy * w + qx;
      if (qx >= 0 && qy >= 0 && qx < w && qy < h && data[q] && !piece[q]) { piece[q] = 1; stack.push(q); }
    }
  }
  const out = new Uint8Array(w * h);
  const st: number[] = [];
  for (let p = 0; p < w * h; p++) {
    const x = p % w, y = (p - x) / w;
    if ((x === 0 || y === 0 || x === w - 1 || y === h - 1) && !piece[p]) { out[p] = 1; st.push(p); }
  }
  while (st.length) {
    const p = st.pop()!;
    const x = p % w;
    for (const q of [x > 0 ? p - 1 : -1, x < w - 1 ? p + 1 : -1, p - w, p + w]) {
      if (q >= 0 && q < w * h && !piece[q] && !out[q]) { out[q] = 1; st.push(q); }
    }
  }
  return out.reduce((s, v) => s + (v ? 0 : 1), 0);
}

describe('traceContours: properties over random blobs', () => {
  it('passes the brute-force boundary checks, outer and holes', () => {
    fc.assert(fc.property(blobArb, (m) => { expectValid(m); }), { numRuns: 300 });
  });

  it('Pick’s theorem: area = filled pixels − points / 2 − 1 when no point repeats', () => {
    fc.assert(
      fc.property(blobArb, (m) => {
        const { outer } = traceContours(m);
        const p = outer.points;
        const n = p.length / 2;
        const filled = filledCount(m, [p[0], p[1]]);
        const keys = new Set<number>();
        for (let i = 0; i < p.length; i += 2) keys.add(p[i + 1] * m.width + p[i]);
        if (keys.size === n && n >= 3) expect(signedArea(p)).toBe(filled - n / 2 - 1);
        else expect(signedArea(p)).toBeLessThanOrEqual(filled);
      }),
      { numRuns: 300 },
    );
  });

  it('metamorphic: translating the mask translates the contours point by point', () => {
    fc.assert(
      fc.property(blobArb, fc.nat(6), fc.nat(6), (m, dx, dy) => {
        const a = traceContours(m);
        const b = traceContours(translateMask(m, dx, dy, m.width + 7, m.height + 7));
        expect(pts(b.outer)).toEqual(pts(a.outer).map((v, i) => v + (i % 2 === 0 ? dx : dy)));
        expect(b.holes.length).toBe(a.holes.length);
      }),
      { numRuns: 100 },
    );
  });

  it('metamorphic: rotating the mask by 90° rotates the contour (same cycle, another start)', () => {
    fc.assert(
      fc.property(blobArb.filter((m) => largestIsUnique(m)), (m) => {
        const a = traceContours(m);
        const r = rotateMask90(m);
        const b = traceContours(r);
        const mapped = pts(a.outer).map((v, i, arr) => (i % 2 === 0 ? m.height - 1 - arr[i + 1] : arr[i - 1]));
        expect(isCyclicShift(mapped, pts(b.outer))).toBe(true);
        expect(b.holes.length).toBe(a.holes.length);
      }),
      { numRuns: 100 },
    );
  });
});

function largestIsUnique(m: Mask): boolean {
  // Ties between equal pieces are broken by raster order, which a rotation changes.
  const { width: w, height: h, data } = m;
  const seen = new Uint8Array(w * h);
  const sizes: number[] = [];
  for (let s = 0; s < w * h; s++) {
    if (!data[s] || seen[s]) continue;
    let size = 0;
    const stack = [s];
    seen[s] = 1;
    while (stack.length) {
      const p = stack.pop()!;
      size++;
      const x = p % w, y = (p - x) / w;
      for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
        const qx = x + dx, qy = y + dy, q = qy * w + qx;
        if (qx >= 0 && qy >= 0 && qx < w && qy < h && data[q] && !seen[q]) { seen[q] = 1; stack.push(q); }
      }
    }
    sizes.push(size);
  }
  sizes.sort((a, b) => b - a);
  return sizes.length === 1 || sizes[0] > sizes[1];
}

function isCyclicShift(a: number[], b: number[]): boolean {
  if (a.length !== b.length) return false;
  const n = a.length / 2;
  for (let s = 0; s < n; s++) {
    let ok = true;
    for (let i = 0; i < a.length && ok; i++) ok = a[i] === b[(i + 2 * s) % a.length];
    if (ok) return true;
  }
  return false;
}

// Speed is measured by `npm run bench` (scripts/bench.ts), not by a timed test.
describe('traceContours: a 1024×1024 silhouette', () => {
  it('passes the brute-force boundary check', () => {
    const m = bigSilhouette();
    expect(checkContour(m, traceContours(m).outer)).toEqual([]);
  });
});
