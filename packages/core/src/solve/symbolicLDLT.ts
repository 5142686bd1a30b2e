import { HoneError } from '../errors.ts';
import type { SparseSymmetricMatrix } from '../types.ts';
import type { LDLTSymbolic } from './LDLTFactor.ts';
import { orderMinimumDegree } from './orderMinimumDegree.ts';

/**
 * Symbolic LDLᵀ analysis: ordering, elimination tree and column counts of L for a matrix's pattern.
 *
 * This follows Tim Davis's LDL package (ACM TOMS 31(4), 2005): the elimination tree and the number of
 * entries in each column of L are found together, one row of L at a time, by walking each row's upper
 * entries up the tree until a node already marked for that row. Written by hand because no well-kept
 * sparse Cholesky exists on npm. Values are not read: factor any matrix of the same pattern with
 * `numericLDLT` as often as needed.
 *
 * @param matrix Lower triangle of a symmetric matrix; only its pattern is used.
 * @param ordering Optional fill-reducing permutation (`ordering[k]` = original index eliminated k-th);
 *   by default `orderMinimumDegree(matrix)`. Pass the identity for the natural order.
 * @returns The symbolic analysis, with workspace for `numericLDLT`.
 * @throws HoneError `BAD_ARGUMENT` when `ordering` is not a permutation of 0..size−1 or an entry of the
 *   matrix is out of range or above the diagonal.
 * @example const sym = symbolicLDLT(a); const f = numericLDLT(sym, a); const x = solveLDLT(f, b);
 */
export function symbolicLDLT(matrix: SparseSymmetricMatrix, ordering?: Int32Array): LDLTSymbolic {
  const n = matrix.size;
  const permutation = ordering ?? orderMinimumDegree(matrix);
  const inversePermutation = invertPermutation(permutation, n);
  const upper = permutedUpper(matrix, inversePermutation);
  const parent = new Int32Array(n);
  const flags = new Int32Array(n);
  const counts = new Int32Array(n);
  const { starts, rows } = upper;
  for (let k = 0; k < n; k++) {
    parent[k] = -1;
    flags[k] = k;
    for (let p = starts[k]; p < starts[k + 1]; p++) {
      // Row k of L has an entry in every column met on the path from i up the tree to row k's marks.
      for (let i = rows[p]; flags[i] !== k; i = parent[i]) {
        if (parent[i] === -1) parent[i] = k;
        counts[i]++;
        flags[i] = k;
      }
    }
  }
  const columnStarts = new Int32Array(n + 1);
  for (let k = 0; k < n; k++) columnStarts[k + 1] = columnStarts[k] + counts[k];
  return {
    size: n, inputEntries: matrix.columnStarts[n], permutation, inversePermutation, parent, columnStarts,
    upperColumnStarts: starts, upperRowIndices: rows, upperSource: upper.source, upperConjugate: upper.conjugate,
    scratchValues: new Float64Array(2 * n), scratchPattern: new Int32Array(n), scratchFlags: flags, scratchCounts: counts,
  };
}

/** Checks that `perm` is a permutation of 0..n−1 and returns its inverse. */
function invertPermutation(perm: Int32Array, n: number): Int32Array {
  if (perm.length !== n) throw new HoneError('BAD_ARGUMENT', `ordering has length ${perm.length}, the matrix has size ${n}`);
  const inverse = new Int32Array(n).fill(-1);
  for (let k = 0; k < n; k++) {
    const i = perm[k];
    if (!(i >= 0 && i < n) || inverse[i] !== -1) throw new HoneError('BAD_ARGUMENT', `ordering is not a permutation (entry ${k} = ${i})`);
    inverse[i] = k;
  }
  return inverse;
}

/**
 * The upper triangle of P·A·Pᵀ by columns (the rows of the lower triangle, renumbered), each entry with
 * the index of its value in A and whether it is that value's mirror. Rows within a column are not sorted: the up-looking factorisation does not need it.
 */
function permutedUpper(
  matrix: SparseSymmetricMatrix,
  inverse: Int32Array,
): { starts: Int32Array; rows: Int32Array; source: Int32Array; conjugate: Uint8Array } {
  const { size: n, columnStarts, rowIndices } = matrix;
  const nnz = columnStarts[n];
  const starts = new Int32Array(n + 1);
  for (let j = 0; j < n; j++) {
    for (let p = columnStarts[j]; p < columnStarts[j + 1]; p++) {
      const i = rowIndices[p];
      if (!(i >= j && i < n)) throw new HoneError('BAD_ARGUMENT', `entry (${i}, ${j}) is not in the lower triangle of a ${n}×${n} matrix`);
      starts[Math.max(inverse[i], inverse[j]) + 1]++;
    }
  }
  for (let k = 0; k < n; k++) starts[k + 1] += starts[k];
  const fill = starts.slice(0, n);
  const rows = new Int32Array(nnz);
  const source = new Int32Array(nnz);
  const conjugate = new Uint8Array(nnz);
  for (let j = 0; j < n; j++) {
    for (let p = columnStarts[j]; p < columnStarts[j + 1]; p++) {
      const a = inverse[rowIndices[p]];
      const b = inverse[j];
      const at = fill[Math.max(a, b)]++;
      rows[at] = Math.min(a, b);
      source[at] = p;
      conjugate[at] = a > b ? 1 : 0; // the upper entry mirrors the stored lower one (matters for Hermitian matrices)
    }
  }
  return { starts, rows, source, conjugate };
}
