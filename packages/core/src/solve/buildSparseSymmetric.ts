import { HoneError } from '../errors.ts';
import type { SparseSymmetricMatrix } from '../types.ts';

/**
 * Builds a symmetric sparse matrix (lower triangle, CSC, rows sorted) from triplets, summing duplicates.
 *
 * A triplet (i, j, v) adds v to entry (i, j) and, by symmetry, to (j, i): give each off-diagonal
 * coupling once, in either triangle (an entry given as (i, j) and again as (j, i) is summed twice).
 * Runs in O(size + count) with two counting sorts, no comparison sort.
 *
 * @param size The matrix is `size × size` (≥ 0).
 * @param rows Row index of each triplet, `0 ≤ rows[t] < size`.
 * @param columns Column index of each triplet, `0 ≤ columns[t] < size`.
 * @param values Value of each triplet (finite).
 * @param count How many triplets to read from the three arrays (default `rows.length`), so callers may over-allocate.
 * @returns A new `SparseSymmetricMatrix`; entries that sum to zero are kept (the pattern is structural).
 * @throws HoneError `BAD_ARGUMENT` for an index out of range, a non-finite value, or arrays shorter than `count`.
 * @example const m = buildSparseSymmetric(2, [0, 1, 1], [0, 0, 1], [4, -1, 3]); // [[4, -1], [-1, 3]]
 */
export function buildSparseSymmetric(
  size: number,
  rows: ArrayLike<number>,
  columns: ArrayLike<number>,
  values: ArrayLike<number>,
  count: number = rows.length,
): SparseSymmetricMatrix {
  checkTriplets(size, rows, columns, values, count);
  // Pass 1: bucket the (lower-triangle) triplets by row; pass 2: bucket those by column in row order,
  // which leaves the rows sorted within each column.
  const rowStarts = new Int32Array(size + 1);
  for (let t = 0; t < count; t++) rowStarts[Math.max(rows[t], columns[t]) + 1]++;
  for (let i = 0; i < size; i++) rowStarts[i + 1] += rowStarts[i];
  const byRowColumn = new Int32Array(count);
  const byRowValue = new Float64Array(count);
  const rowNext = rowStarts.slice(0, size);
  for (let t = 0; t < count; t++) {
    const i = Math.max(rows[t], columns[t]);
    const at = rowNext[i]++;
    byRowColumn[at] = Math.min(rows[t], columns[t]);
    byRowValue[at] = values[t];
  }
  const columnCounts = new Int32Array(size + 1);
  for (let t = 0; t < count; t++) columnCounts[byRowColumn[t] + 1]++;
  for (let j = 0; j < size; j++) columnCounts[j + 1] += columnCounts[j];
  const sortedRows = new Int32Array(count);
  const sortedValues = new Float64Array(count);
  const columnNext = columnCounts.slice(0, size);
  for (let i = 0; i < size; i++) {
    for (let p = rowStarts[i]; p < rowStarts[i + 1]; p++) {
      const at = columnNext[byRowColumn[p]]++;
      sortedRows[at] = i;
      sortedValues[at] = byRowValue[p];
    }
  }
  return sumDuplicates(size, columnCounts, sortedRows, sortedValues);
}

/** Collapses runs of equal row indices within each column (already sorted) into one summed entry. */
function sumDuplicates(size: number, starts: Int32Array, rows: Int32Array, values: Float64Array): SparseSymmetricMatrix {
  const columnStarts = new Int32Array(size + 1);
  let kept = 0;
  for (let j = 0; j < size; j++) {
    columnStarts[j] = kept;
    for (let p = starts[j]; p < starts[j + 1]; p++) {
      if (kept > columnStarts[j] && rows[kept - 1] === rows[p]) {
        values[kept - 1] += values[p];
      } else {
        rows[kept] = rows[p];
        values[kept] = values[p];
        kept++;
      }
    }
  }
  columnStarts[size] = kept;
  return { size, columnStarts, rowIndices: rows.slice(0, kept), values: values.slice(0, kept) };
}

/** Validates the triplet arrays once at the entry point. */
function checkTriplets(size: number, rows: ArrayLike<number>, columns: ArrayLike<number>, values: ArrayLike<number>, count: number): void {
  if (!Number.isInteger(size) || size < 0) throw new HoneError('BAD_ARGUMENT', `matrix size ${size} is not a non-negative integer`);
  if (!Number.isInteger(count) || count < 0 || rows.length < count || columns.length < count || values.length < count) {
    throw new HoneError('BAD_ARGUMENT', `triplet arrays hold fewer than ${count} entries`);
  }
  for (let t = 0; t < count; t++) {
    const i = rows[t];
    const j = columns[t];
    if (!(Number.isInteger(i) && Number.isInteger(j) && i >= 0 && j >= 0 && i < size && j < size)) {
      throw new HoneError('BAD_ARGUMENT', `triplet ${t} has index (${i}, ${j}) outside a ${size}×${size} matrix`);
    }
    if (!Number.isFinite(values[t])) throw new HoneError('BAD_ARGUMENT', `triplet ${t} has non-finite value ${values[t]}`);
  }
}
