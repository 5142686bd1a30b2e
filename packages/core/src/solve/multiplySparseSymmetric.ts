import { HoneError } from '../errors.ts';
import type { SparseSymmetricMatrix } from '../types.ts';

/**
 * Multiplies a symmetric sparse matrix (lower triangle stored) by a vector: y = A·x.
 *
 * @param matrix Lower triangle of a symmetric matrix.
 * @param x `matrix.size` numbers.
 * @param out Optional result of `matrix.size` (must not be `x`); no allocation when given.
 * @returns y, in `out` when given.
 * @throws HoneError `BAD_ARGUMENT` when a vector has the wrong length.
 * @example const residual = multiplySparseSymmetric(a, x); // compare with b
 */
export function multiplySparseSymmetric(matrix: SparseSymmetricMatrix, x: Float64Array, out?: Float64Array): Float64Array {
  const { size: n, columnStarts, rowIndices, values } = matrix;
  const y = out ?? new Float64Array(n);
  if (x.length !== n || y.length !== n) throw new HoneError('BAD_ARGUMENT', `vector length ${x.length} / ${y.length} does not match the matrix size ${n}`);
  y.fill(0);
  for (let j = 0; j < n; j++) {
    const xj = x[j];
    let sum = 0;
    for (let p = columnStarts[j]; p < columnStarts[j + 1]; p++) {
      const i = rowIndices[p];
      const a = values[p];
      if (i === j) {
        sum += a * xj;
      } else {
        y[i] += a * xj; // lower entry (i, j) ...
        sum += a * x[i]; // ... and its mirror (j, i)
      }
    }
    y[j] += sum;
  }
  return y;
}
