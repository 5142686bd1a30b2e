import type { SparseSymmetricMatrix } from '../types.ts';

// Plain-data types of the sparse LDLᵀ factorisation (symbolicLDLT → numericLDLT → solveLDLT).

/**
 * The pattern-only part of an LDLᵀ factorisation of P·A·Pᵀ: ordering, elimination tree, column pointers
 * of L, and the permuted upper-triangle pattern of A with a map back to A's value slots, so that any matrix
 * with A's exact pattern can be factored again without redoing this work. The `scratch*` arrays are
 * workspace for `numericLDLT` (their content is meaningless between calls).
 */
export interface LDLTSymbolic {
  /** The matrix is `size × size`. */
  readonly size: number;
  /** Number of stored entries of the lower-triangle input this was built for (its pattern must not change). */
  readonly inputEntries: number;
  /** `permutation[k]` = the original index eliminated k-th (row k of P·A·Pᵀ is row `permutation[k]` of A). */
  readonly permutation: Int32Array;
  /** `inversePermutation[permutation[k]] = k`. */
  readonly inversePermutation: Int32Array;
  /** Elimination tree of P·A·Pᵀ: `parent[k]` > k, or −1 for a root. */
  readonly parent: Int32Array;
  /** `size + 1` offsets of L's strictly-lower columns in `rowIndices` / `values` of the factor. */
  readonly columnStarts: Int32Array;
  /** Column pointers (`size + 1`) of the upper triangle of P·A·Pᵀ (diagonal included). */
  readonly upperColumnStarts: Int32Array;
  /** Row index (in permuted numbering, ≤ column) of each upper entry. */
  readonly upperRowIndices: Int32Array;
  /** Index into the input matrix's `values` of each upper entry. */
  readonly upperSource: Int32Array;
  /** 1 where the upper entry is the mirror (j, i) of the stored entry (i, j): its value is conjugated for a Hermitian matrix. */
  readonly upperConjugate: Uint8Array;
  /** Workspace of 2·size numbers (real and imaginary parts of one sparse row). */
  readonly scratchValues: Float64Array;
  readonly scratchPattern: Int32Array;
  readonly scratchFlags: Int32Array;
  readonly scratchCounts: Int32Array;
}

/**
 * A numeric LDLᵀ factorisation P·A·Pᵀ = L·D·Lᵀ: L unit lower triangular (its unit diagonal not stored), in
 * compressed sparse columns with rows ascending; D diagonal, all positive. `work` is scratch for `solveLDLT`.
 */
export interface LDLTFactor extends LDLTSymbolic {
  /** Row indices of L's strictly-lower entries, column by column (see `columnStarts`), in permuted numbering. */
  readonly rowIndices: Int32Array;
  /** Values of L's strictly-lower entries. */
  readonly values: Float64Array;
  /** D's diagonal, `size` positive pivots in elimination order. */
  readonly diagonal: Float64Array;
  /** Scratch vector of 2·size for the permuted solves (`solveLDLT` uses the first half, `solveLDLTPair` all). */
  readonly work: Float64Array;
}

/**
 * A Hermitian sparse matrix: the lower triangle (CSC, as `SparseSymmetricMatrix`) of H, entry (i, j) with
 * i ≥ j being `values[p] + i·imaginary[p]`; the upper triangle is its conjugate. Diagonal imaginary parts must be 0.
 */
export interface SparseHermitianMatrix extends SparseSymmetricMatrix {
  /** Imaginary part of each stored entry. */
  readonly imaginary: Float64Array;
}

/**
 * A numeric LDLᴴ factorisation P·H·Pᵀ = L·D·Lᴴ of a Hermitian positive-definite matrix: L complex unit lower
 * triangular, D real positive. `work` holds 2·size numbers of scratch (interleaved re, im) for `solveLDLTHermitian`.
 */
export interface LDLTHermitianFactor extends LDLTFactor {
  /**
   * L's strictly-lower entries as complex numbers, interleaved: entry p (of `rowIndices`) is
   * `values[2p] + i·values[2p + 1]`. Why interleaved: the solves read both parts of each entry together, and one
   * stream is about a quarter faster than two (20k-vertex ARAP system: 4.1–4.6 ms against 5.9 ms per solve).
   */
  readonly values: Float64Array;
}
