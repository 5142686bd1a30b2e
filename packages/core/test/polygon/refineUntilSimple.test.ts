import { describe, expect, it } from 'vitest';
import { refineUntilSimple } from '../../src/polygon/refineUntilSimple.ts';
import { resampleEvenly } from '../../src/polygon/resampleEvenly.ts';
import { douglasPeuckerClosed } from '../../src/polygon/douglasPeuckerClosed.ts';
import { findEdgeConflicts } from '../../src/polygon/findEdgeConflicts.ts';
import { separateRepeatedPoints } from '../../src/polygon/separateRepeatedPoints.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import { checkSimplePolygon } from '../../src/check/checkSimplePolygon.ts';
import { emptyMask, maskFromRows, neckedDiscs, paintDisc, paintRect, rng } from '../contour/shapes.ts';

describe('separateRepeatedPoints', () => {
  it('opens necks, spurs and an X into simple polygons, moving each repeated point by a fifth of its shorter edge', () => {
    const spur = paintRect(paintRect(emptyMask(30, 20), 2, 2, 12, 12), 12, 6, 25, 7);
    const x = maskFromRows(['#...#', '.#.#.', '..#..', '.#.#.', '#...#']);
    for (const m of [neckedDiscs(1), neckedDiscs(4), spur, x]) {
      const p = traceContours(m).outer.points;
      const q = separateRepeatedPoints(p);
      expect(checkSimplePolygon(q)).toEqual([]);
      for (let i = 0; i < p.length; i += 2) {
        const d = Math.hypot(q[i] - p[i], q[i + 1] - p[i + 1]);
        // Pixel-centre edges are 1 or √2 long.
        expect(d === 0 || Math.abs(d - 0.2) < 1e-9 || Math.abs(d - 0.2 * Math.SQRT2) < 1e-9).toBe(true);
      }
    }
  });

  it('leaves an outline without repeated points unchanged', () => {
    const p = traceContours(paintDisc(emptyMask(40, 40), 20, 20, 12)).outer.points;
    expect(Array.from(separateRepeatedPoints(p))).toEqual(Array.from(p));
  });
});

describe('refineUntilSimple', () => {
  it('untangles every resampled outline that came out non-simple (random thin blobs)', () => {
    let tangled = 0;
    for (let seed = 0; seed < 300; seed++) {
      const r = rng(seed);
      const w = 20 + Math.floor(r() * 60);
      const m = emptyMask(w, w);
      for (let k = 0; k < 4; k++) paintDisc(m, r() * w, r() * w, 1 + r() * w * 0.2);
      for (let k = 0; k < 6; k++) {
        const x = Math.floor(r() * w);
        const y = Math.floor(r() * w);
        paintRect(m, x, y, x + Math.floor((r() * w) / 2) + 1, y + 1);
        paintRect(m, x, y, x + 1, y + Math.floor((r() * w) / 2) + 1);
      }
      const source = separateRepeatedPoints(traceContours(m).outer.points);
      if (source.length < 8 || findEdgeConflicts(source).length > 0) continue;
      const kept = douglasPeuckerClosed(source, 1);
      if (kept.length < 3) continue;
      const outline = resampleEvenly(source, kept, 3);
      if (findEdgeConflicts(outline.points).length === 0) continue;
      tangled++;
      expect(checkSimplePolygon(refineUntilSimple(source, outline))).toEqual([]);
    }
    // The test is only meaningful if resampling really tangles some outlines.
    expect(tangled).toBeGreaterThan(10);
  });

  it('returns a simple outline untouched', () => {
    const source = traceContours(paintDisc(emptyMask(60, 60), 30, 30, 20)).outer.points;
    const outline = resampleEvenly(source, douglasPeuckerClosed(source, 0.75), 4);
    expect(refineUntilSimple(source, outline)).toBe(outline.points);
  });
});
