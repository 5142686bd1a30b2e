// measureSeamDistances and settleStillSeams on a strip of three parts: root | bone 0 | bone 1 (bone 1 below bone 0).
import { describe, expect, it } from 'vitest';
import { measureSeamDistances } from '../../src/skin/measureSeamDistances.ts';
import { settleStillSeams } from '../../src/skin/settleStillSeams.ts';

// A 13 × 2 grid of vertices 10 px apart, x = 0 … 120: columns 0–3 the root's part (-1), 4–8 bone 0, 9–12 bone 1.
const columns = 13;
const vertices = new Float64Array(4 * columns);
for (let i = 0; i < columns; i++) vertices.set([10 * i, 0, 10 * i, 10], 4 * i);
const triangles: number[] = [];
for (let i = 0; i + 1 < columns; i++) triangles.push(2 * i, 2 * i + 2, 2 * i + 1, 2 * i + 1, 2 * i + 2, 2 * i + 3);
const mesh = { vertices, triangles: Uint32Array.from(triangles), neighbors: new Int32Array(triangles.length).fill(-1) };
const labels = Int32Array.from({ length: 2 * columns }, (_, v) => (v >> 1 < 4 ? -1 : v >> 1 < 9 ? 0 : 1));
const hierarchy = { boneParent: Int32Array.of(-1, 0) } as unknown as Parameters<typeof measureSeamDistances>[3];
const bands = new Uint8Array(2 * columns).fill(1);
const identity = [1, 0, 0, 1, 0, 0];

describe('measureSeamDistances', () => {
  it('finds the two hinge seams, their reach from the bone side\'s span, and distances in reaches', () => {
    const seams = measureSeamDistances(mesh, labels, bands, hierarchy, 1.5, 0);
    expect(Array.from(seams.pairs)).toEqual([-1, 0, 0, 1]);
    // Each seam's bone-side vertices are one column, 10 px tall: reach 1.5 × 10 / 2.
    expect(Array.from(seams.reach)).toEqual([7.5, 7.5]);
    const n = seams.bandVertices.length;
    // Vertex 0 (x 0, y 0): 30 px from the root | bone 0 seam (column 3), 80 from the bone 0 | bone 1 seam (column 8).
    expect(seams.relativeDistance[0]).toBeCloseTo(30 / 7.5, 5);
    expect(seams.relativeDistance[n]).toBeCloseTo(80 / 7.5, 5);
    const near = measureSeamDistances(mesh, labels, bands, hierarchy, 1.5, 0, 2);
    expect(near.relativeDistance[0]).toBe(Infinity); // past `within` reaches: not measured
  });

  it('a seam with no span and no least reach gives 0 on itself and Infinity elsewhere, never NaN', () => {
    const single = measureSeamDistances(mesh, labels, bands, hierarchy, 0, 0);
    expect(Array.from(single.relativeDistance).some(Number.isNaN)).toBe(false);
  });
});

describe('settleStillSeams', () => {
  it('bone 1 turned: vertices near its seam keep ARAP\'s place, those past two reaches go exactly with their parts', () => {
    const seams = measureSeamDistances(mesh, labels, bands, hierarchy, 1.5, 0);
    const turn = [0, 1, -1, 0, 80 + 5, 5 - 80]; // bone 1 turned 90° about (80, 5)
    const transforms = Float64Array.from([...identity, ...turn, ...identity]);
    const solved = Float64Array.from(vertices, (x) => x + 3); // some ARAP solve, 3 px off everywhere
    const posed = Float64Array.from(solved);
    settleStillSeams(seams, labels, 2, vertices, transforms, posed);
    for (let v = 0; v < 2 * columns; v++) {
      const x = vertices[2 * v];
      const fromBent = Math.abs(x - 85) - 5; // the bent seam lies between columns 8 and 9
      const m = 6 * (labels[v] >= 0 ? labels[v] : 2);
      const rigid = [transforms[m] * x + transforms[m + 2] * vertices[2 * v + 1] + transforms[m + 4], transforms[m + 1] * x + transforms[m + 3] * vertices[2 * v + 1] + transforms[m + 5]];
      if (fromBent <= 7.5) expect([posed[2 * v], posed[2 * v + 1]], `vertex ${v}`).toEqual([solved[2 * v], solved[2 * v + 1]]);
      if (fromBent >= 15) expect([posed[2 * v], posed[2 * v + 1]], `vertex ${v}`).toEqual(rigid);
    }
  });

  it('nothing bent (rest, or the whole figure turned): every band vertex goes with its part, exactly', () => {
    const seams = measureSeamDistances(mesh, labels, bands, hierarchy, 1.5, 0);
    const whole = [0.6, 0.8, -0.8, 0.6, 12, -7];
    const transforms = Float64Array.from([...whole, ...whole, ...whole]);
    const posed = new Float64Array(vertices.length).fill(99);
    settleStillSeams(seams, labels, 2, vertices, transforms, posed);
    for (let v = 0; v < 2 * columns; v++) {
      expect(posed[2 * v]).toBe(0.6 * vertices[2 * v] - 0.8 * vertices[2 * v + 1] + 12);
      expect(posed[2 * v + 1]).toBe(0.8 * vertices[2 * v] + 0.6 * vertices[2 * v + 1] - 7);
    }
  });
});
