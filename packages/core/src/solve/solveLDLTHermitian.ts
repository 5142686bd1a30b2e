import { HoneError } from '../errors.ts';
import type { LDLTHermitianFactor } from './LDLTFactor.ts';

/**
 * Solves H·z = b with a factor P·H·Pᵀ = L·D·Lᴴ; complex vectors interleaved `[re0, im0, re1, im1, ...]`.
 *
 * Allocates nothing when `out` is given (it uses the factor's `work`, so one solve at a time); `out` may be `rhs`.
 *
 * @param factor From `numericLDLTHermitian`.
 * @param rhs b, `2 · factor.size` numbers; not modified unless it is also `out`.
 * @param out Optional result of `2 · factor.size`.
 * @returns z, in `out` when given.
 * @throws HoneError `BAD_ARGUMENT` when a vector has the wrong length.
 * @example const z = solveLDLTHermitian(factor, b, z);
 */
export function solveLDLTHermitian(factor: LDLTHermitianFactor, rhs: Float64Array, out?: Float64Array): Float64Array {
  const n = factor.size;
  const result = out ?? new Float64Array(2 * n);
  if (rhs.length !== 2 * n || result.length !== 2 * n) {
    throw new HoneError('BAD_ARGUMENT', `vector length ${rhs.length} / ${result.length} does not match 2 × the factor's size ${n}`);
  }
  const { permutation: perm, columnStarts: Lp, rowIndices: Li, values: L, diagonal: D, work: x } = factor;
  for (let k = 0; k < n; k++) {
    x[2 * k] = rhs[2 * perm[k]];
    x[2 * k + 1] = rhs[2 * perm[k] + 1];
  }
  for (let j = 0; j < n; j++) {
    const xr = x[2 * j];
    const xm = x[2 * j + 1];
    for (let p = Lp[j], end = Lp[j + 1]; p < end; p++) {
      const r = 2 * Li[p];
      const lr = L[2 * p];
      const lm = L[2 * p + 1];
      x[r] -= lr * xr - lm * xm;
      x[r + 1] -= lr * xm + lm * xr;
    }
  }
  for (let j = 0; j < n; j++) {
    x[2 * j] /= D[j];
    x[2 * j + 1] /= D[j];
  }
  for (let j = n - 1; j >= 0; j--) {
    let sr = x[2 * j];
    let sm = x[2 * j + 1];
    for (let p = Lp[j], end = Lp[j + 1]; p < end; p++) {
      const r = 2 * Li[p];
      const lr = L[2 * p];
      const lm = L[2 * p + 1];
      const yr = x[r];
      const ym = x[r + 1];
      // (Lᴴ)[j, r] = conj(L[r, j])
      sr -= lr * yr + lm * ym;
      sm -= lr * ym - lm * yr;
    }
    x[2 * j] = sr;
    x[2 * j + 1] = sm;
  }
  for (let k = 0; k < n; k++) {
    result[2 * perm[k]] = x[2 * k];
    result[2 * perm[k] + 1] = x[2 * k + 1];
  }
  return result;
}
