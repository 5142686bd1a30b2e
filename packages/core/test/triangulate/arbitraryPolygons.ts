// fast-check arbitraries of random simple polygons for the CDT and axis property tests.
import fc from 'fast-check';
import type { Contour } from '../../src/types.ts';
import { cellOutline, cleanCells } from './shapes.ts';

/**
 * Random star-shaped polygons around (200, 200): 4–60 points, every angular gap under π (so the
 * polygon is simple), radii 20–150 px, coordinates on a 1/64-px grid (so ×2, 90° turns and integer
 * shifts are exact).
 */
export function arbitraryStar(): fc.Arbitrary<Contour> {
  return fc
    .integer({ min: 4, max: 60 })
    .chain((n) =>
      fc.tuple(
        fc.array(fc.double({ min: 1, max: 2, noNaN: true }), { minLength: n, maxLength: n }),
        fc.array(fc.double({ min: 20, max: 150, noNaN: true }), { minLength: n, maxLength: n }),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
      ),
    )
    .map(([gaps, radii, phase]) => {
      const total = gaps.reduce((s, g) => s + g, 0);
      const points = new Float64Array(2 * gaps.length);
      let angle = phase;
      for (let i = 0; i < gaps.length; i++) {
        points[2 * i] = Math.round((200 + radii[i] * Math.cos(angle)) * 64) / 64;
        points[2 * i + 1] = Math.round((200 + radii[i] * Math.sin(angle)) * 64) / 64;
        angle += (2 * Math.PI * gaps[i]) / total;
      }
      return { points };
    });
}

/**
 * Random orthogonal blobs: a random walk painting cells of a 12×12 grid, cleaned into one simple
 * region, outlined on 10-px cells with corners only or edges split every 5 px (many cocircular points).
 */
export function arbitraryBlob(): fc.Arbitrary<Contour> {
  return fc
    .tuple(fc.array(fc.integer({ min: 0, max: 3 }), { minLength: 5, maxLength: 80 }), fc.boolean())
    .map(([steps, split]) => {
      const size = 12;
      const cells = new Uint8Array(size * size);
      let x = 6, y = 6;
      cells[y * size + x] = 1;
      for (const s of steps) {
        x = Math.min(size - 2, Math.max(1, x + (s === 0 ? 1 : s === 1 ? -1 : 0)));
        y = Math.min(size - 2, Math.max(1, y + (s === 2 ? 1 : s === 3 ? -1 : 0)));
        cells[y * size + x] = 1;
      }
      return cellOutline(cleanCells({ width: size, height: size, cells }, 6 * size + 6), 10, split ? 5 : 0);
    });
}
