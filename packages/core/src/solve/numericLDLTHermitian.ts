import { HoneError } from '../errors.ts';
import { pushEliminationPath } from './pushEliminationPath.ts';
import type { LDLTHermitianFactor, LDLTSymbolic, SparseHermitianMatrix } from './LDLTFactor.ts';

/** As in `numericLDLT`: a pivot at or below this fraction of its diagonal entry means "not positive-definite". */
const pivotTolerance = 1e-13;

/**
 * Numeric LDLᴴ factorisation of a Hermitian positive-definite sparse matrix (complex L, real D).
 *
 * The same up-looking algorithm as `numericLDLT` in complex arithmetic; the symbolic analysis is the real
 * one (`symbolicLDLT` on the matrix: only its pattern counts). A 2n×2n real system whose 2×2 blocks are all
 * of the form [a −b; b a] (a similarity, as in Igarashi's ARAP step 1) is an n×n Hermitian one: factoring it
 * this way keeps the vertex-level pattern and costs about half the flops of the real 2n×2n factorisation.
 *
 * @param symbolic From `symbolicLDLT` on a matrix of this exact pattern.
 * @param matrix Lower triangle of H (real parts in `values`, imaginary parts in `imaginary`).
 * @param into Optional factor to overwrite (same `symbolic`); returned.
 * @returns The factor P·H·Pᵀ = L·D·Lᴴ.
 * @throws HoneError `BAD_ARGUMENT` when H is not positive-definite (see `numericLDLT`) or its pattern differs from the analysed one.
 * @example const f = numericLDLTHermitian(symbolicLDLT(h), h); const z = solveLDLTHermitian(f, b);
 */
export function numericLDLTHermitian(symbolic: LDLTSymbolic, matrix: SparseHermitianMatrix, into?: LDLTHermitianFactor): LDLTHermitianFactor {
  const n = symbolic.size;
  if (matrix.size !== n || matrix.columnStarts[n] !== symbolic.inputEntries) {
    throw new HoneError('BAD_ARGUMENT', `matrix pattern (${matrix.size}×${matrix.size}, ${matrix.columnStarts[matrix.size]} entries) differs from the analysed one`);
  }
  const nnzL = symbolic.columnStarts[n];
  const factor: LDLTHermitianFactor = into ?? {
    ...symbolic, rowIndices: new Int32Array(nnzL), values: new Float64Array(2 * nnzL),
    diagonal: new Float64Array(n), work: new Float64Array(2 * n),
  };
  const { parent, columnStarts: Lp, upperColumnStarts: Cp, upperRowIndices: Ci, upperSource: source, upperConjugate: conj } = symbolic;
  const { scratchValues: Y, scratchPattern: pattern, scratchFlags: flags, scratchCounts: Lnz } = symbolic;
  const { rowIndices: Li, values: L, diagonal: D } = factor;
  const Ar = matrix.values;
  const Am = matrix.imaginary;
  for (let k = 0; k < n; k++) {
    Y[2 * k] = 0; // interleaved: row i's real part in Y[2i], imaginary in Y[2i + 1]
    Y[2 * k + 1] = 0;
    let top = n;
    flags[k] = k;
    Lnz[k] = 0;
    let akk = 0;
    for (let p = Cp[k]; p < Cp[k + 1]; p++) {
      const i = Ci[p];
      const s = source[p];
      Y[2 * i] += Ar[s];
      Y[2 * i + 1] += conj[p] ? -Am[s] : Am[s];
      if (i === k) akk += Ar[s];
      top = pushEliminationPath(i, k, parent, flags, pattern, top);
    }
    let dk = Y[2 * k];
    Y[2 * k] = 0;
    Y[2 * k + 1] = 0;
    for (; top < n; top++) {
      const i = pattern[top];
      const yr = Y[2 * i];
      const ym = Y[2 * i + 1];
      Y[2 * i] = 0;
      Y[2 * i + 1] = 0;
      const end = Lp[i] + Lnz[i];
      for (let p = Lp[i]; p < end; p++) {
        const r = 2 * Li[p];
        const lr = L[2 * p];
        const lm = L[2 * p + 1];
        Y[r] -= lr * yr - lm * ym;
        Y[r + 1] -= lr * ym + lm * yr;
      }
      const di = D[i];
      dk -= (yr * yr + ym * ym) / di; // L[k,i] = conj(y_i) / D_i, and D_k −= L[k,i]·y_i = |y_i|² / D_i
      Li[end] = k;
      L[2 * end] = yr / di;
      L[2 * end + 1] = -ym / di;
      Lnz[i]++;
    }
    if (!(akk > 0) || !(dk > pivotTolerance * akk) || !Number.isFinite(dk)) {
      throw new HoneError('BAD_ARGUMENT', `matrix is not positive-definite: pivot ${dk} for diagonal ${akk} at row ${symbolic.permutation[k]}`);
    }
    D[k] = dk;
  }
  return factor;
}
