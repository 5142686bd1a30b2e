import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { labelRuns } from '../../src/contour/labelRuns.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import type { RunList } from '../../src/mask/pushRun.ts';
import type { Mask } from '../../src/types.ts';
import { flatPicture, paint, shapeMask } from '../mask/helpers.ts';
import { bigSilhouette, emptyMask, paintDisc, paintRect } from './shapes.ts';

/** The mask's foreground runs, found the plain way; `split` cuts each run longer than 2 into two touching runs. */
function runsOf(mask: Mask, split = false): RunList {
  const { width: w, height: h, data } = mask;
  const out: number[] = [];
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (!data[y * w + x] || (x > 0 && data[y * w + x - 1])) continue;
      let end = x;
      while (end < w && data[y * w + end]) end++;
      if (split && end - x > 2) out.push(y, x, x + 1, 0, y, x + 1, end, 0);
      else out.push(y, x, end, 0);
    }
  }
  return { runs: Int32Array.from(out), runCount: out.length / 4 };
}

const same = (mask: Mask, list: RunList) => {
  const a = labelRuns(mask);
  const b = labelRuns(mask, list);
  expect(b).toEqual(a);
  expect(traceContours(mask, list)).toEqual(traceContours(mask));
};

const blobArb = fc
  .record({
    w: fc.integer({ min: 1, max: 24 }),
    h: fc.integer({ min: 1, max: 24 }),
    discs: fc.array(fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0.5, max: 7, noNaN: true }), fc.boolean()), { minLength: 1, maxLength: 6 }),
    noise: fc.array(fc.nat(), { maxLength: 40 }),
  })
  .map(({ w, h, discs, noise }) => {
    const m = emptyMask(w, h);
    discs.forEach(([x, y, r, rect], k) => (rect ? paintRect(m, Math.round(x * w - r), Math.round(y * h - r), Math.round(x * w + r), Math.round(y * h), k % 3 === 2 ? 0 : 1) : paintDisc(m, x * w, y * h, r, k % 3 === 2 ? 0 : 1)));
    for (const k of noise) m.data[k % (w * h)] ^= 1;
    return m;
  })
  .filter((m) => m.data.some((v) => v === 1));

describe('traceContours and labelRuns from the foreground runs', () => {
  it('give exactly what the pass over the mask gives, on random blobs (touching runs too)', () => {
    fc.assert(
      fc.property(blobArb, (m) => {
        same(m, runsOf(m));
        same(m, runsOf(m, true));
      }),
      { numRuns: 400 },
    );
  });

  it('on a 1024×1024 silhouette', () => {
    const m = bigSilhouette();
    same(m, runsOf(m));
  });

  it("computeMask's runs are exactly its mask (background and alpha), and absent with keepPieces", () => {
    const w = 120;
    const ring = shapeMask(w, w, (x, y) => (x - 60) ** 2 + (y - 60) ** 2 < 45 ** 2 && (x - 60) ** 2 + (y - 60) ** 2 >= 12 ** 2);
    const speck = shapeMask(w, w, (x, y) => x >= 2 && x < 5 && y >= 2 && y < 5);
    for (const paper of [[255, 255, 255, 255], [0, 0, 0, 0]]) {
      const p = flatPicture(w, w, paper);
      paint(p, ring, [20, 20, 20, 255]);
      paint(p, speck, [20, 20, 20, 255]);
      const { mask, runs } = computeMask(p);
      expect(runs).toBeDefined();
      expect(runsOf(mask)).toEqual({ runs: runs!.runs.subarray(0, 4 * runs!.runCount), runCount: runs!.runCount });
      expect(computeMask(p, { keepPieces: true }).runs).toBeUndefined();
    }
  });
});
