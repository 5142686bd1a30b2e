// The mesh's ARAP elimination order, computed once and restricted to each set of pins' free vertices
// (orderArapVertices, precomputeArap's `ordering`).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { orderArapVertices } from '../../src/arap/orderArapVertices.ts';
import { precomputeArap } from '../../src/arap/precomputeArap.ts';
import { solveArap } from '../../src/arap/solveArap.ts';
import { barMesh, starMesh } from './meshes.ts';

const star = starMesh(1500);
const vertexCount = star.vertices.length / 2;
const ordering = orderArapVertices(star.triangles, vertexCount);

/** L's entries below the diagonal: the fill the ordering leaves. */
const fill = (pre: ReturnType<typeof precomputeArap>) => pre.rigidFactor!.columnStarts[pre.rigidFactor!.size];

describe('orderArapVertices', () => {
  it('is every vertex once, a vertex in no triangle too', () => {
    expect(Array.from(ordering).sort((a, b) => a - b)).toEqual(Array.from({ length: vertexCount }, (_, i) => i));
    const bar = barMesh(4, 3, 10);
    const withLoose = orderArapVertices(bar.triangles, 12 + 2);
    expect(Array.from(withLoose).sort((a, b) => a - b)).toEqual(Array.from({ length: 14 }, (_, i) => i));
  });

  it('property: for random pins and targets, precomputeArap in the mesh order solves as with its own ordering (1e-7 px) and fills L within 5 % of it', () => {
    fc.assert(
      fc.property(fc.uniqueArray(fc.integer({ min: 0, max: vertexCount - 1 }), { minLength: 2, maxLength: 40 }), fc.integer({ min: 1, max: 1000 }), (pins, seed) => {
        const pinned = Int32Array.from(pins);
        const own = precomputeArap(star, pinned);
        const ordered = precomputeArap(star, pinned, ordering);
        const targets = new Float64Array(2 * pins.length);
        for (let k = 0; k < pins.length; k++) {
          targets[2 * k] = star.vertices[2 * pins[k]] + 40 * Math.sin(seed + 3 * k);
          targets[2 * k + 1] = star.vertices[2 * pins[k] + 1] + 40 * Math.cos(seed + 5 * k);
        }
        const a = solveArap(own, targets);
        const b = solveArap(ordered, targets);
        for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i])).toBeLessThan(1e-7);
        expect(fill(ordered)).toBeLessThanOrEqual(1.05 * fill(own));
      }),
      { numRuns: 25, seed: 1225 },
    );
  });

  it('at rest the mesh order returns the rest shape exactly, as without it', () => {
    const pins = Int32Array.of(0, 100, 700, 1200);
    const targets = new Float64Array(8);
    for (let k = 0; k < 4; k++) [targets[2 * k], targets[2 * k + 1]] = [star.vertices[2 * pins[k]], star.vertices[2 * pins[k] + 1]];
    expect(Array.from(solveArap(precomputeArap(star, pins, ordering), targets))).toEqual(Array.from(star.vertices));
  });

  it('rejects an ordering that is not every vertex once, and triangles naming a missing vertex, with BAD_ARGUMENT', () => {
    const bar = barMesh(6, 3, 10);
    const pins = Int32Array.of(0, 17);
    const good = orderArapVertices(bar.triangles, 18);
    expect(() => precomputeArap(bar, pins, good.subarray(1))).toThrow(/holds 17 vertex ids, the mesh has 18/);
    const twice = Int32Array.from(good);
    twice[3] = twice[4];
    expect(() => precomputeArap(bar, pins, twice)).toThrow(/twice/);
    const outside = Int32Array.from(good);
    outside[0] = 18;
    expect(() => precomputeArap(bar, pins, outside)).toThrow(/outside the mesh/);
    expect(() => orderArapVertices(bar.triangles, 10)).toThrow(/names vertex 1\d, the mesh has 10/);
  });
});
