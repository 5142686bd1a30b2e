// paintOrder: the editor paints the posed mesh in the order the export draws it (renderFrame): by depth layer, then
// still before moved, the most moved on top.
import { describe, expect, it } from 'vitest';
import { paintOrder, rankLayers, underRoot } from '../src/render/paintOrder.ts';

// Four triangles side by side, 10 px apart: (0, 1, 2), (3, 4, 5), (6, 7, 8), (9, 10, 11).
const rest = Float64Array.from({ length: 24 }, (_, i) => (i % 2 === 0 ? 10 * Math.floor(i / 6) + (i % 6) : (i % 6) - 1));
const triangles = Uint32Array.from({ length: 12 }, (_, i) => i);
/** `rest` with triangle t's corners moved by (dx, 0) each. */
function moved(shifts: number[]): Float64Array {
  const out = Float64Array.from(rest);
  shifts.forEach((dx, t) => { for (let k = 0; k < 3; k++) out[2 * (3 * t + k)] += dx; });
  return out;
}

describe('paintOrder', () => {
  it('at rest, one layer: mesh order', () => {
    expect(Array.from(paintOrder(new Int32Array(4), rest, rest, triangles))).toEqual([0, 1, 2, 3]);
  });

  it('the most moved is painted last (on top); solver drift under half a pixel counts as still, ties keep mesh order', () => {
    expect(Array.from(paintOrder(new Int32Array(4), rest, moved([30, 0.2, 5, 0]), triangles))).toEqual([1, 3, 2, 0]);
  });

  it('depth layers come first: a cut part sent back stays under a body that barely moved', () => {
    const layers = Int32Array.of(-1, 0, 0, 1);
    expect(Array.from(paintOrder(layers, rest, moved([30, 2, 0, 0]), triangles))).toEqual([0, 2, 1, 3]);
  });

  it('layers far apart paint as their ranks do (buckets grow with the distinct layers, not their span)', () => {
    const spread = Int32Array.of(900, -5, 900, 40);
    expect(Array.from(rankLayers(spread))).toEqual([2, 0, 2, 1]);
    const posed = moved([0, 3, 8, 0]);
    expect(Array.from(paintOrder(rankLayers(spread), rest, posed, triangles))).toEqual(Array.from(paintOrder(Int32Array.of(2, 0, 2, 1), rest, posed, triangles)));
    expect(Array.from(paintOrder(rankLayers(spread), rest, posed, triangles))).toEqual([1, 3, 0, 2]);
  });

  it('motion counts against the figure\'s own transform: the whole figure carried along is still', () => {
    const root = [1, 0, 0, 1, 50, -20];
    const carried = underRoot(rest, root);
    const posed = Float64Array.from(carried);
    for (let k = 0; k < 3; k++) posed[2 * k] += 12; // triangle 0 moves 12 px relative to the figure
    expect(Array.from(paintOrder(new Int32Array(4), carried, posed, triangles))).toEqual([1, 2, 3, 0]);
    expect(Array.from(paintOrder(new Int32Array(4), rest, carried, triangles))).toEqual([0, 1, 2, 3]);
    expect(underRoot(rest, undefined)).toBe(rest);
  });
});
