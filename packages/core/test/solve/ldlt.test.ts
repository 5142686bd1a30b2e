import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { isHoneError } from '../../src/errors.ts';
import { buildSparseSymmetric } from '../../src/solve/buildSparseSymmetric.ts';
import { factorLDLT } from '../../src/solve/factorLDLT.ts';
import { multiplySparseSymmetric } from '../../src/solve/multiplySparseSymmetric.ts';
import { numericLDLT } from '../../src/solve/numericLDLT.ts';
import { orderMinimumDegree } from '../../src/solve/orderMinimumDegree.ts';
import { solveLDLT } from '../../src/solve/solveLDLT.ts';
import { solveLDLTPair } from '../../src/solve/solveLDLTPair.ts';
import { symbolicLDLT } from '../../src/solve/symbolicLDLT.ts';
import type { SparseSymmetricMatrix } from '../../src/types.ts';
import { barMesh, starMesh } from '../arap/meshes.ts';
import { denseSolve, reverseCuthillMcKee, toDense } from './dense.ts';

const identity = (n: number) => Int32Array.from({ length: n }, (_, i) => i);

/** A random sparse SPD matrix: random symmetric off-diagonal pattern, strictly diagonally dominant. */
const spdArbitrary = fc
  .record({
    n: fc.integer({ min: 1, max: 40 }),
    density: fc.double({ min: 0, max: 0.5, noNaN: true }),
    seed: fc.integer({ min: 1, max: 2 ** 30 }),
    withDenseRow: fc.boolean(),
  })
  .map(({ n, density, seed, withDenseRow }) => {
    let state = seed;
    const random = () => ((state = (state * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    const rows: number[] = [];
    const cols: number[] = [];
    const vals: number[] = [];
    const rowSum = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < i; j++) {
        if (random() >= density && !(withDenseRow && j === 0)) continue;
        const v = random() * 2 - 1;
        rows.push(i);
        cols.push(j);
        vals.push(v);
        rowSum[i] += Math.abs(v);
        rowSum[j] += Math.abs(v);
      }
    }
    for (let i = 0; i < n; i++) {
      rows.push(i);
      cols.push(i);
      vals.push(rowSum[i] + 0.1 + random());
    }
    const rhs = Float64Array.from({ length: n }, () => random() * 10 - 5);
    return { matrix: buildSparseSymmetric(n, rows, cols, vals), rhs };
  });

/** The edge Laplacian of a mesh plus `shift` × identity. */
function meshLaplacian(triangles: Uint32Array, n: number, shift: number): SparseSymmetricMatrix {
  const rows: number[] = [];
  const cols: number[] = [];
  const vals: number[] = [];
  for (let v = 0; v < n; v++) rows.push(v), cols.push(v), vals.push(shift);
  for (let t = 0; t < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k];
      const b = triangles[t + ((k + 1) % 3)];
      rows.push(a, b, a);
      cols.push(b, b, a);
      vals.push(-1, 1, 1);
    }
  }
  return buildSparseSymmetric(n, rows, cols, vals);
}

function maxDifference(a: Float64Array, b: Float64Array): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

describe('buildSparseSymmetric', () => {
  it('sums duplicates, mirrors upper-triangle triplets and sorts rows', () => {
    const m = buildSparseSymmetric(3, [2, 0, 1, 0, 2, 2, 1], [0, 2, 1, 0, 2, 0, 0], [1, 2, 5, 4, 6, 3, -1]);
    expect(Array.from(m.columnStarts)).toEqual([0, 3, 4, 5]);
    expect(Array.from(m.rowIndices)).toEqual([0, 1, 2, 1, 2]);
    expect(Array.from(m.values)).toEqual([4, -1, 6, 5, 6]);
  });
  it('rejects an index out of range or a non-finite value', () => {
    expect(() => buildSparseSymmetric(2, [2], [0], [1])).toThrow(/outside a 2×2/);
    expect(() => buildSparseSymmetric(2, [1], [0], [Number.NaN])).toThrow(/non-finite/);
  });
});

describe('orderMinimumDegree', () => {
  it('returns a permutation for random patterns (empty columns and dense rows included)', () => {
    fc.assert(
      fc.property(spdArbitrary, ({ matrix }) => {
        const perm = orderMinimumDegree(matrix);
        expect(perm.length).toBe(matrix.size);
        expect(Array.from(perm).sort((a, b) => a - b)).toEqual(Array.from(identity(matrix.size)));
      }),
      { numRuns: 200 },
    );
  });
  it('returns a permutation on large dense-row patterns', () => {
    const n = 300;
    const rows: number[] = [];
    const cols: number[] = [];
    for (let i = 0; i < n; i++) rows.push(i, i), cols.push(i, 0); // node 0 is adjacent to all: a dense row
    for (let i = 1; i + 1 < n; i++) rows.push(i + 1), cols.push(i);
    const m = buildSparseSymmetric(n, rows, cols, new Float64Array(rows.length).fill(1));
    const perm = orderMinimumDegree(m);
    expect(Array.from(perm).sort((a, b) => a - b)).toEqual(Array.from(identity(n)));
    expect(perm[n - 1]).toBe(0); // the dense node is ordered last
  });
  it('fills far less than the natural order and reverse Cuthill–McKee on mesh Laplacians', () => {
    for (const mesh of [barMesh(60, 60, 1), starMesh(3000)]) {
      const n = mesh.vertices.length / 2;
      const m = meshLaplacian(mesh.triangles, n, 1);
      const amd = symbolicLDLT(m).columnStarts[n];
      const natural = symbolicLDLT(m, identity(n)).columnStarts[n];
      const rcm = symbolicLDLT(m, reverseCuthillMcKee(m)).columnStarts[n];
      // Measured: grid 54k vs RCM 276k / natural 214k; star 38k vs RCM 54k / natural 718k.
      expect(amd).toBeLessThan(0.75 * rcm);
      expect(amd).toBeLessThan(0.3 * natural);
    }
  });
});

describe('factorLDLT and solveLDLT', () => {
  it('match a dense solve on random SPD matrices, in natural and minimum-degree order', () => {
    fc.assert(
      fc.property(spdArbitrary, ({ matrix, rhs }) => {
        const expected = denseSolve(toDense(matrix), rhs);
        const scale = Math.max(1, ...Array.from(expected, Math.abs));
        for (const ordering of [undefined, identity(matrix.size)]) {
          const x = solveLDLT(factorLDLT(matrix, ordering), rhs);
          expect(maxDifference(x, expected)).toBeLessThan(1e-10 * scale);
        }
      }),
      { numRuns: 200 },
    );
  });
  it('solve mesh Laplacians + identity to a tiny residual, and the paired solve equals two solves', () => {
    const mesh = starMesh(2000);
    const n = mesh.vertices.length / 2;
    const m = meshLaplacian(mesh.triangles, n, 1e-3);
    const factor = factorLDLT(m);
    const b = Float64Array.from({ length: n }, (_, i) => Math.sin(i));
    const c = Float64Array.from({ length: n }, (_, i) => Math.cos(3 * i));
    const out = new Float64Array(n);
    const x = solveLDLT(factor, b, out);
    expect(x).toBe(out);
    expect(maxDifference(multiplySparseSymmetric(m, x), b)).toBeLessThan(1e-9);
    const pair = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) (pair[2 * i] = b[i]), (pair[2 * i + 1] = c[i]);
    solveLDLTPair(factor, pair, pair);
    const y = solveLDLT(factor, c);
    for (let i = 0; i < n; i++) {
      expect(pair[2 * i]).toBeCloseTo(x[i], 9);
      expect(pair[2 * i + 1]).toBeCloseTo(y[i], 9);
    }
  });
  it('refactors new values on the same pattern in place', () => {
    const mesh = barMesh(20, 8, 1);
    const n = mesh.vertices.length / 2;
    const a = meshLaplacian(mesh.triangles, n, 1);
    const factor = factorLDLT(a);
    const b2 = meshLaplacian(mesh.triangles, n, 5);
    const values = factor.values;
    const again = numericLDLT(factor, b2, factor);
    expect(again).toBe(factor);
    expect(again.values).toBe(values);
    const rhs = Float64Array.from({ length: n }, (_, i) => i % 7);
    expect(maxDifference(solveLDLT(again, rhs), denseSolve(toDense(b2), rhs))).toBeLessThan(1e-10);
  });
  it('throws BAD_ARGUMENT on a matrix that is not positive-definite or singular', () => {
    const indefinite = buildSparseSymmetric(2, [0, 1, 1], [0, 0, 1], [1, 2, 1]);
    const mesh = barMesh(5, 5, 1);
    const singular = meshLaplacian(mesh.triangles, 25, 0); // constants are in the kernel
    for (const m of [indefinite, singular]) {
      let error: unknown;
      try {
        factorLDLT(m);
      } catch (e) {
        error = e;
      }
      expect(isHoneError(error) && error.code).toBe('BAD_ARGUMENT');
      expect(String(error)).toMatch(/not positive-definite/);
    }
  });
  it('rejects an ordering that is not a permutation', () => {
    const m = buildSparseSymmetric(3, [0, 1, 2], [0, 1, 2], [1, 1, 1]);
    expect(() => factorLDLT(m, Int32Array.of(0, 0, 2))).toThrow(/not a permutation/);
    expect(() => factorLDLT(m, Int32Array.of(0, 1))).toThrow(/length 2/);
  });
});
