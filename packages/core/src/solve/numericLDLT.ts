import { HoneError } from '../errors.ts';
import { pushEliminationPath } from './pushEliminationPath.ts';
import type { SparseSymmetricMatrix } from '../types.ts';
import type { LDLTFactor, LDLTSymbolic } from './LDLTFactor.ts';

/** A pivot at or below this fraction of its diagonal entry means the matrix is (numerically) not positive-definite. */
const pivotTolerance = 1e-13;

/**
 * Numeric LDLᵀ factorisation of a symmetric positive-definite matrix whose pattern `symbolic` was built for.
 *
 * Up-looking, row by row, as in Tim Davis's LDL package (ACM TOMS 31(4), 2005): row k of L is a sparse
 * triangular solve whose pattern is the tree reach of row k's upper entries. Give `into` (a factor from an
 * earlier call with the same `symbolic`) to refactor a matrix with the same pattern and new values without
 * allocating.
 *
 * @param symbolic From `symbolicLDLT` on a matrix of this exact pattern.
 * @param matrix Lower triangle of the symmetric positive-definite matrix to factor.
 * @param into Optional factor to overwrite (same `symbolic`); returned.
 * @returns The factor P·A·Pᵀ = L·D·Lᵀ.
 * @throws HoneError `BAD_ARGUMENT` when the matrix is not positive-definite (a pivot ≤ 1e−13 × its diagonal
 *   entry, or a non-finite one: a singular system, e.g. a mesh piece with no pinned vertex), or its pattern
 *   differs from the one `symbolic` was built for.
 * @example const f = numericLDLT(symbolicLDLT(a), a);
 */
export function numericLDLT(symbolic: LDLTSymbolic, matrix: SparseSymmetricMatrix, into?: LDLTFactor): LDLTFactor {
  const n = symbolic.size;
  if (matrix.size !== n || matrix.columnStarts[n] !== symbolic.inputEntries) {
    throw new HoneError('BAD_ARGUMENT', `matrix pattern (${matrix.size}×${matrix.size}, ${matrix.columnStarts[matrix.size]} entries) differs from the analysed one`);
  }
  const nnzL = symbolic.columnStarts[n];
  const factor: LDLTFactor = into ?? {
    ...symbolic, rowIndices: new Int32Array(nnzL), values: new Float64Array(nnzL), diagonal: new Float64Array(n), work: new Float64Array(2 * n),
  };
  const { parent, columnStarts: Lp, upperColumnStarts: Cp, upperRowIndices: Ci, upperSource: source } = symbolic;
  const { scratchValues: Y, scratchPattern: pattern, scratchFlags: flags, scratchCounts: Lnz } = symbolic;
  const { rowIndices: Li, values: Lx, diagonal: D } = factor;
  const Ax = matrix.values;
  for (let k = 0; k < n; k++) {
    Y[k] = 0;
    let top = n;
    flags[k] = k;
    Lnz[k] = 0;
    let akk = 0;
    for (let p = Cp[k]; p < Cp[k + 1]; p++) {
      const i = Ci[p];
      const a = Ax[source[p]];
      Y[i] += a;
      if (i === k) akk += a;
      top = pushEliminationPath(i, k, parent, flags, pattern, top);
    }
    let dk = Y[k];
    Y[k] = 0;
    for (; top < n; top++) {
      const i = pattern[top];
      const yi = Y[i];
      Y[i] = 0;
      const end = Lp[i] + Lnz[i];
      for (let p = Lp[i]; p < end; p++) Y[Li[p]] -= Lx[p] * yi;
      const lki = yi / D[i];
      dk -= lki * yi;
      Li[end] = k;
      Lx[end] = lki;
      Lnz[i]++;
    }
    if (!(akk > 0) || !(dk > pivotTolerance * akk) || !Number.isFinite(dk)) {
      throw new HoneError('BAD_ARGUMENT', `matrix is not positive-definite: pivot ${dk} for diagonal ${akk} at row ${symbolic.permutation[k]}`);
    }
    D[k] = dk;
  }
  return factor;
}
