import { HoneError } from '../errors.ts';
import type { LDLTFactor } from './LDLTFactor.ts';

/**
 * Solves A·x = b and A·y = c at once with one real factor, the two right-hand sides interleaved
 * `[b0, c0, b1, c1, ...]` (e.g. the x and y coordinates of 2D points): one pass over L for both, which
 * is nearly twice as fast as two `solveLDLT` calls on large factors.
 *
 * Allocates nothing when `out` is given: it uses `factor.work`, which `numericLDLT` sizes 2·size for this; `out` may be `rhs`.
 *
 * @param factor From `factorLDLT` or `numericLDLT`.
 * @param rhs `2 · factor.size` numbers, the two right-hand sides interleaved; not modified unless it is also `out`.
 * @param out Optional result of `2 · factor.size`, the two solutions interleaved.
 * @returns The solutions, in `out` when given.
 * @throws HoneError `BAD_ARGUMENT` when a vector has the wrong length or the factor's work vector is too short.
 * @example const xy = solveLDLTPair(laplacianFactor, rhsXY, xy);
 */
export function solveLDLTPair(factor: LDLTFactor, rhs: Float64Array, out?: Float64Array): Float64Array {
  const n = factor.size;
  const result = out ?? new Float64Array(2 * n);
  const x = factor.work;
  if (rhs.length !== 2 * n || result.length !== 2 * n || x.length < 2 * n) {
    throw new HoneError('BAD_ARGUMENT', `vector length ${rhs.length} / ${result.length} does not match 2 × the factor's size ${n}`);
  }
  const { permutation: perm, columnStarts: Lp, rowIndices: Li, values: Lx, diagonal: D } = factor;
  for (let k = 0; k < n; k++) {
    x[2 * k] = rhs[2 * perm[k]];
    x[2 * k + 1] = rhs[2 * perm[k] + 1];
  }
  for (let j = 0; j < n; j++) {
    const xa = x[2 * j];
    const xb = x[2 * j + 1];
    for (let p = Lp[j], end = Lp[j + 1]; p < end; p++) {
      const r = 2 * Li[p];
      x[r] -= Lx[p] * xa;
      x[r + 1] -= Lx[p] * xb;
    }
  }
  for (let j = 0; j < n; j++) {
    x[2 * j] /= D[j];
    x[2 * j + 1] /= D[j];
  }
  for (let j = n - 1; j >= 0; j--) {
    let sa = x[2 * j];
    let sb = x[2 * j + 1];
    for (let p = Lp[j], end = Lp[j + 1]; p < end; p++) {
      const r = 2 * Li[p];
      sa -= Lx[p] * x[r];
      sb -= Lx[p] * x[r + 1];
    }
    x[2 * j] = sa;
    x[2 * j + 1] = sb;
  }
  for (let k = 0; k < n; k++) {
    result[2 * perm[k]] = x[2 * k];
    result[2 * perm[k] + 1] = x[2 * k + 1];
  }
  return result;
}
