import { HoneError } from '../errors.ts';
import type { LDLTFactor } from './LDLTFactor.ts';

/**
 * Solves A·x = b with a factor P·A·Pᵀ = L·D·Lᵀ: permute, forward substitution, diagonal, back substitution.
 *
 * Allocates nothing when `out` is given (it uses the factor's own `work` vector, so one factor serves one
 * solve at a time). `out` may be `rhs` itself.
 *
 * @param factor From `factorLDLT` or `numericLDLT`.
 * @param rhs Right-hand side b, `factor.size` numbers; not modified unless it is also `out`.
 * @param out Optional result vector of `factor.size`.
 * @returns x, in `out` when given.
 * @throws HoneError `BAD_ARGUMENT` when `rhs` or `out` has the wrong length.
 * @example const x = solveLDLT(factor, b, x);
 */
export function solveLDLT(factor: LDLTFactor, rhs: Float64Array, out?: Float64Array): Float64Array {
  const n = factor.size;
  const result = out ?? new Float64Array(n);
  if (rhs.length !== n || result.length !== n) {
    throw new HoneError('BAD_ARGUMENT', `vector length ${rhs.length} / ${result.length} does not match the factor's size ${n}`);
  }
  const { permutation: perm, columnStarts: Lp, rowIndices: Li, values: Lx, diagonal: D, work: x } = factor;
  for (let k = 0; k < n; k++) x[k] = rhs[perm[k]];
  for (let j = 0; j < n; j++) {
    const xj = x[j];
    if (xj === 0) continue;
    for (let p = Lp[j], end = Lp[j + 1]; p < end; p++) x[Li[p]] -= Lx[p] * xj;
  }
  for (let j = 0; j < n; j++) x[j] /= D[j];
  for (let j = n - 1; j >= 0; j--) {
    let s = x[j];
    for (let p = Lp[j], end = Lp[j + 1]; p < end; p++) s -= Lx[p] * x[Li[p]];
    x[j] = s;
  }
  for (let k = 0; k < n; k++) result[perm[k]] = x[k];
  return result;
}
