import type { SparseSymmetricMatrix } from '../types.ts';
import type { LDLTFactor } from './LDLTFactor.ts';
import { numericLDLT } from './numericLDLT.ts';
import { symbolicLDLT } from './symbolicLDLT.ts';

/**
 * Factors a sparse symmetric positive-definite matrix as P·A·Pᵀ = L·D·Lᵀ (symbolic analysis, then numeric).
 *
 * A compact hand-written sparse LDLᵀ (no well-kept sparse Cholesky exists on npm): fill-reducing ordering
 * by approximate minimum degree unless one is given, elimination tree and column counts, then an
 * up-looking numeric factorisation after Tim Davis's LDL. To refactor new values on the same pattern, keep
 * the symbolic part: `numericLDLT(factor, newMatrix, factor)` reuses every array.
 *
 * @param matrix Lower triangle of a symmetric positive-definite matrix.
 * @param ordering Optional permutation (`ordering[k]` = original index eliminated k-th); default
 *   `orderMinimumDegree(matrix)`; pass the identity for the natural order.
 * @returns The factor, a plain object of typed arrays (see `LDLTFactor`).
 * @throws HoneError `BAD_ARGUMENT` when the matrix is not positive-definite or `ordering` is not a permutation.
 * @example const x = solveLDLT(factorLDLT(a), b);
 */
export function factorLDLT(matrix: SparseSymmetricMatrix, ordering?: Int32Array): LDLTFactor {
  return numericLDLT(symbolicLDLT(matrix, ordering), matrix);
}
