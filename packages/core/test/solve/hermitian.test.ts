import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildSparseSymmetric } from '../../src/solve/buildSparseSymmetric.ts';
import type { SparseHermitianMatrix } from '../../src/solve/LDLTFactor.ts';
import { numericLDLTHermitian } from '../../src/solve/numericLDLTHermitian.ts';
import { numericLDLT } from '../../src/solve/numericLDLT.ts';
import { numericLDLTAlongside } from '../../src/solve/numericLDLTAlongside.ts';
import { solveLDLTHermitian } from '../../src/solve/solveLDLTHermitian.ts';
import { symbolicLDLT } from '../../src/solve/symbolicLDLT.ts';
import { denseSolve } from './dense.ts';

/** A random sparse Hermitian positive-definite matrix (diagonally dominant) with its real 2n×2n dense form. */
const hermitianArbitrary = fc
  .record({ n: fc.integer({ min: 1, max: 30 }), density: fc.double({ min: 0, max: 0.6, noNaN: true }), seed: fc.integer({ min: 1, max: 2 ** 30 }) })
  .map(({ n, density, seed }) => {
    let state = seed;
    const random = () => ((state = (state * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    const rows: number[] = [];
    const cols: number[] = [];
    const re: number[] = [];
    const im: number[] = [];
    const dense = new Float64Array(4 * n * n); // real form: z = x + iy ↦ [x; y] interleaved, entry a+ib ↦ [a −b; b a]
    const put = (i: number, j: number, a: number, b: number) => {
      const N = 2 * n;
      dense[2 * i * N + 2 * j] += a;
      dense[2 * i * N + 2 * j + 1] -= b;
      dense[(2 * i + 1) * N + 2 * j] += b;
      dense[(2 * i + 1) * N + 2 * j + 1] += a;
    };
    const sums = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < i; j++) {
        if (random() >= density) continue;
        const a = random() * 2 - 1;
        const b = random() * 2 - 1;
        rows.push(i), cols.push(j), re.push(a), im.push(b);
        put(i, j, a, b);
        put(j, i, a, -b);
        sums[i] += Math.hypot(a, b);
        sums[j] += Math.hypot(a, b);
      }
    }
    for (let i = 0; i < n; i++) {
      const d = sums[i] + 0.1 + random();
      rows.push(i), cols.push(i), re.push(d), im.push(0);
      put(i, i, d, 0);
    }
    const real = buildSparseSymmetric(n, rows, cols, re);
    const matrix: SparseHermitianMatrix = { ...real, imaginary: buildSparseSymmetric(n, rows, cols, im).values };
    const rhs = Float64Array.from({ length: 2 * n }, () => random() * 4 - 2);
    return { matrix, dense, rhs };
  });

describe('numericLDLTHermitian and solveLDLTHermitian', () => {
  it('match a dense solve of the equivalent real 2n×2n system on random Hermitian positive-definite matrices', () => {
    fc.assert(
      fc.property(hermitianArbitrary, fc.boolean(), ({ matrix, dense, rhs }, natural) => {
        const ordering = natural ? Int32Array.from({ length: matrix.size }, (_, i) => i) : undefined;
        const factor = numericLDLTHermitian(symbolicLDLT(matrix, ordering), matrix);
        const z = solveLDLTHermitian(factor, rhs);
        const expected = denseSolve(dense, rhs);
        for (let i = 0; i < z.length; i++) expect(Math.abs(z[i] - expected[i])).toBeLessThan(1e-10);
      }),
      { numRuns: 200 },
    );
  });
  it('throws BAD_ARGUMENT on a Hermitian matrix that is not positive-definite', () => {
    const real = buildSparseSymmetric(2, [0, 1, 1], [0, 0, 1], [1, 0, 1]);
    const matrix: SparseHermitianMatrix = { ...real, imaginary: Float64Array.of(0, 2, 0) }; // |off-diagonal| = 2 > 1
    expect(() => numericLDLTHermitian(symbolicLDLT(matrix), matrix)).toThrow(/not positive-definite/);
  });
});

describe('numericLDLTAlongside', () => {
  it('gives both factors bit for bit as numericLDLT and numericLDLTHermitian do, sharing the row indices', () => {
    fc.assert(
      fc.property(hermitianArbitrary, ({ matrix }) => {
        // The real system: the Hermitian one's real parts made diagonally dominant (same pattern).
        const real = { ...matrix, values: matrix.values.map((v, i) => v + (matrix.rowIndices[i] === columnOf(matrix, i) ? 2 : 0)) };
        const symbolic = symbolicLDLT(real);
        const both = numericLDLTAlongside(symbolic, real, matrix);
        const alone = numericLDLT(symbolicLDLT(real), real);
        const aloneHermitian = numericLDLTHermitian(symbolicLDLT(real), matrix);
        expect(both.real.rowIndices).toBe(both.hermitian.rowIndices);
        expect(Array.from(both.real.rowIndices)).toEqual(Array.from(alone.rowIndices));
        expect(Array.from(both.real.values)).toEqual(Array.from(alone.values));
        expect(Array.from(both.real.diagonal)).toEqual(Array.from(alone.diagonal));
        expect(Array.from(both.hermitian.values)).toEqual(Array.from(aloneHermitian.values));
        expect(Array.from(both.hermitian.diagonal)).toEqual(Array.from(aloneHermitian.diagonal));
      }),
      { numRuns: 100 },
    );
  });
  it('throws BAD_ARGUMENT when either matrix is not positive-definite', () => {
    const real = buildSparseSymmetric(2, [0, 1, 1], [0, 0, 1], [1, 0, 1]);
    const bad: SparseHermitianMatrix = { ...real, imaginary: Float64Array.of(0, 2, 0) };
    const good: SparseHermitianMatrix = { ...real, imaginary: Float64Array.of(0, 0.5, 0) };
    expect(() => numericLDLTAlongside(symbolicLDLT(real), real, bad)).toThrow(/not positive-definite/);
    const singular = buildSparseSymmetric(2, [0, 1, 1], [0, 0, 1], [1, 1, 1]);
    expect(() => numericLDLTAlongside(symbolicLDLT(singular), singular, good)).toThrow(/not positive-definite/);
  });
});

/** The column of stored entry i of a CSC matrix. */
function columnOf(matrix: SparseHermitianMatrix, i: number): number {
  let j = 0;
  while (matrix.columnStarts[j + 1] <= i) j++;
  return j;
}
