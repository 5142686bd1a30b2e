import { HoneError } from '../errors.ts';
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
    ...symbolic, rowIndices: new Int32Array(nnzL), values: new Float64Array(nnzL), imaginary: new Float64Array(nnzL),
    diagonal: new Float64Array(n), work: new Float64Array(2 * n),
  };
  const { parent, columnStarts: Lp, upperColumnStarts: Cp, upperRowIndices: Ci, upperSource: source, upperConjugate: conj } = symbolic;
  const { scratchValues: Y, scratchPattern: pattern, scratchFlags: flags, scratchCounts: Lnz } = symbolic;
  const { rowIndices: Li, values: Lr, imaginary: Lm, diagonal: D } = factor;
  const Ar = matrix.values;
  const Am = matrix.imaginary;
  for (let k = 0; k < n; k++) {
    Y[k] = 0; // real parts in Y[0..n), imaginary parts in Y[n..2n)
    Y[n + k] = 0;
    let top = n;
    flags[k] = k;
    Lnz[k] = 0;
    let akk = 0;
    for (let p = Cp[k]; p < Cp[k + 1]; p++) {
      let i = Ci[p];
      const s = source[p];
      Y[i] += Ar[s];
      Y[n + i] += conj[p] ? -Am[s] : Am[s];
      if (i === k) akk += Ar[s];
      let length = 0;
      for (; flags[i] !== k; i = parent[i]) {
        pattern[length++] = i;
        flags[i] = k;
      }
      while (length > 0) pattern[--top] = pattern[--length];
    }
    let dk = Y[k];
    Y[k] = 0;
    Y[n + k] = 0;
    for (; top < n; top++) {
      const i = pattern[top];
      const yr = Y[i];
      const ym = Y[n + i];
      Y[i] = 0;
      Y[n + i] = 0;
      const end = Lp[i] + Lnz[i];
      for (let p = Lp[i]; p < end; p++) {
        const r = Li[p];
        Y[r] -= Lr[p] * yr - Lm[p] * ym;
        Y[n + r] -= Lr[p] * ym + Lm[p] * yr;
      }
      const di = D[i];
      dk -= (yr * yr + ym * ym) / di; // L[k,i] = conj(y_i) / D_i, and D_k −= L[k,i]·y_i = |y_i|² / D_i
      Li[end] = k;
      Lr[end] = yr / di;
      Lm[end] = -ym / di;
      Lnz[i]++;
    }
    if (!(akk > 0) || !(dk > pivotTolerance * akk) || !Number.isFinite(dk)) {
      throw new HoneError('BAD_ARGUMENT', `matrix is not positive-definite: pivot ${dk} for diagonal ${akk} at row ${symbolic.permutation[k]}`);
    }
    D[k] = dk;
  }
  return factor;
}
