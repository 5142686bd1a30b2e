import { describe, expect, it } from 'vitest';
import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import { simplifyContour } from '../../src/polygon/simplifyContour.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import { strokeToContour } from '../../src/stroke/strokeToContour.ts';
import type { Contour } from '../../src/types.ts';
import { drawingNames, drawingPath, kenneyNames, loadMask } from '../helpers/loadPicture.ts';
import { kenneyMask } from '../contour/kenneyMask.ts';
import { diagonalBridge, emptyMask, neckedDiscs, paintDisc, paintRect, rng } from '../contour/shapes.ts';

/** Constrains every polygon edge, as the CDT step does; throws what Constrainautor throws. */
function constrainAll(points: Float64Array): void {
  const del = new Delaunator(points);
  const con = new Constrainautor(del);
  const n = points.length / 2;
  for (let i = 0; i < n; i++) con.constrainOne(i, (i + 1) % n);
}

const details = [0, 0.25, 0.5, 0.75, 1];

function expectAccepted(contours: readonly Contour[]): void {
  for (const contour of contours) {
    for (const detail of details) {
      const polygon = simplifyContour(contour, { detail }).points;
      expect(() => constrainAll(polygon)).not.toThrow();
    }
  }
}

describe('the CDT (delaunator + Constrainautor) accepts every simplified polygon', () => {
  // Seeds 3, 25, 66, 269, 287, 392, 514, 531 and 579 failed in Constrainautor before coordinates were
  // rounded to 1/64 px (runs of resampled points collinear up to rounding noise).
  it('random blobs with 1-pixel lines (600 seeds, all details)', () => {
    for (let seed = 0; seed < 600; seed++) {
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
      const { outer, holes } = traceContours(m);
      const all = [outer, ...holes].filter((c) => {
        try {
          simplifyContour(c);
          return true;
        } catch (e) {
          return (e as { code?: string }).code !== 'TOO_FEW_POINTS';
        }
      });
      expectAccepted(all);
    }
  });

  it('necks, diagonal bridges and strokes', () => {
    expectAccepted([traceContours(neckedDiscs(1)).outer, traceContours(neckedDiscs(5)).outer, traceContours(diagonalBridge()).outer]);
    const eight: number[] = [];
    for (let i = 0; i < 300; i++) eight.push(200 + 150 * Math.sin((2 * Math.PI * i) / 300), 200 + 60 * Math.sin((4 * Math.PI * i) / 300));
    expectAccepted([strokeToContour(Float64Array.from(eight))]);
  });

  it.each(kenneyNames)('kenney %s', async (name) => {
    const { outer, holes } = traceContours(await kenneyMask(name));
    expectAccepted([outer, ...holes]);
  });

  it.each(drawingNames)('drawing %s', async (name) => {
    const { outer, holes } = traceContours(await loadMask(drawingPath(name, 'mask.png')));
    expectAccepted([outer, ...holes]);
  });
});
