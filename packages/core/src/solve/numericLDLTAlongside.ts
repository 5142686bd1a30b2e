import { HoneError } from '../errors.ts';
import { pushEliminationPath } from './pushEliminationPath.ts';
import type { SparseSymmetricMatrix } from '../types.ts';
import type { LDLTFactor, LDLTHermitianFactor, LDLTSymbolic, SparseHermitianMatrix } from './LDLTFactor.ts';

/** As in `numericLDLT`: a pivot at or below this fraction of its diagonal entry means "not positive-definite". */
const pivotTolerance = 1e-13;

/**
 * `numericLDLT` of a real symmetric matrix and `numericLDLTHermitian` of a Hermitian one with the same pattern,
 * in one pass (ARAP's two systems: the rigid edge Laplacian and the similarity system share the mesh's pattern).
 * Each row's pattern is found once and each entry of L is visited once for both factors, which share their
 * `rowIndices`. The arithmetic is that of the two separate factorisations, in the same order, so the factors are
 * the same bit for bit. Why: both factorisations are bound by the scattered reads of L, not by their flops.
 * @param symbolic From `symbolicLDLT` on a matrix of this exact pattern.
 * @param real Lower triangle of the real symmetric positive-definite matrix A.
 * @param hermitian Lower triangle of the Hermitian positive-definite matrix H, same pattern as `real`.
 * @returns The factors P·A·Pᵀ = L·D·Lᵀ and P·H·Pᵀ = M·E·Mᴴ (`rowIndices` shared).
 * @throws HoneError `BAD_ARGUMENT` when a matrix is not positive-definite (see `numericLDLT`) or a pattern differs from the analysed one.
 * @example const { real, hermitian } = numericLDLTAlongside(symbolicLDLT(a), a, h)
 */
export function numericLDLTAlongside(symbolic: LDLTSymbolic, real: SparseSymmetricMatrix, hermitian: SparseHermitianMatrix): { real: LDLTFactor; hermitian: LDLTHermitianFactor } {
  const n = symbolic.size;
  for (const matrix of [real, hermitian]) {
    if (matrix.size !== n || matrix.columnStarts[n] !== symbolic.inputEntries) {
      throw new HoneError('BAD_ARGUMENT', `matrix pattern (${matrix.size}×${matrix.size}, ${matrix.columnStarts[matrix.size]} entries) differs from the analysed one`);
    }
  }
  const nnzL = symbolic.columnStarts[n];
  const Li = new Int32Array(nnzL);
  const Lx = new Float64Array(nnzL);
  const M = new Float64Array(2 * nnzL);
  const D = new Float64Array(n);
  const E = new Float64Array(n);
  const { parent, columnStarts: Lp, upperColumnStarts: Cp, upperRowIndices: Ci, upperSource: source, upperConjugate: conj } = symbolic;
  const { scratchPattern: pattern, scratchFlags: flags, scratchCounts: Lnz } = symbolic;
  // Row k of A in Y, of H in Z (interleaved re, im).
  const Y = new Float64Array(n);
  const Z = new Float64Array(2 * n);
  const Ax = real.values;
  const Hr = hermitian.values;
  const Hm = hermitian.imaginary;
  for (let k = 0; k < n; k++) {
    let top = n;
    flags[k] = k;
    Lnz[k] = 0;
    let akk = 0;
    let hkk = 0;
    for (let p = Cp[k]; p < Cp[k + 1]; p++) {
      const i = Ci[p];
      const s = source[p];
      Y[i] += Ax[s];
      Z[2 * i] += Hr[s];
      Z[2 * i + 1] += conj[p] ? -Hm[s] : Hm[s];
      if (i === k) {
        akk += Ax[s];
        hkk += Hr[s];
      }
      top = pushEliminationPath(i, k, parent, flags, pattern, top);
    }
    let dk = Y[k];
    let ek = Z[2 * k];
    Y[k] = 0;
    Z[2 * k] = 0;
    Z[2 * k + 1] = 0;
    for (; top < n; top++) {
      const i = pattern[top];
      const yi = Y[i];
      const zr = Z[2 * i];
      const zm = Z[2 * i + 1];
      Y[i] = 0;
      Z[2 * i] = 0;
      Z[2 * i + 1] = 0;
      const end = Lp[i] + Lnz[i];
      for (let p = Lp[i]; p < end; p++) {
        const r = Li[p];
        Y[r] -= Lx[p] * yi;
        const mr = M[2 * p];
        const mm = M[2 * p + 1];
        Z[2 * r] -= mr * zr - mm * zm;
        Z[2 * r + 1] -= mr * zm + mm * zr;
      }
      const lki = yi / D[i];
      dk -= lki * yi;
      const ei = E[i];
      ek -= (zr * zr + zm * zm) / ei;
      Li[end] = k;
      Lx[end] = lki;
      M[2 * end] = zr / ei;
      M[2 * end + 1] = -zm / ei;
      Lnz[i]++;
    }
    if (!(akk > 0) || !(dk > pivotTolerance * akk) || !Number.isFinite(dk)) {
      throw new HoneError('BAD_ARGUMENT', `matrix is not positive-definite: pivot ${dk} for diagonal ${akk} at row ${symbolic.permutation[k]}`);
    }
    if (!(hkk > 0) || !(ek > pivotTolerance * hkk) || !Number.isFinite(ek)) {
      throw new HoneError('BAD_ARGUMENT', `matrix is not positive-definite: pivot ${ek} for diagonal ${hkk} at row ${symbolic.permutation[k]}`);
    }
    D[k] = dk;
    E[k] = ek;
  }
  return {
    real: { ...symbolic, rowIndices: Li, values: Lx, diagonal: D, work: new Float64Array(2 * n) },
    hermitian: { ...symbolic, rowIndices: Li, values: M, diagonal: E, work: new Float64Array(2 * n) },
  };
}
