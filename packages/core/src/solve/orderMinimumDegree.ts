import { HoneError } from '../errors.ts';
import type { SparseSymmetricMatrix } from '../types.ts';
import { createAmdState, eliminateAll, type AmdState } from './amdEliminate.ts';

/**
 * Finds a fill-reducing ordering of a symmetric matrix by approximate minimum degree (AMD).
 *
 * This is the AMD algorithm of Amestoy, Davis & Duff (SIAM J. Matrix Anal. Appl. 17(4), 1996) in the
 * form Tim Davis gives it in "Direct Methods for Sparse Linear Systems" (2006, ch. 7): elimination on a
 * quotient graph held in one workspace array, approximate external degrees from the |Le \ Lk| set
 * differences, element absorption (also aggressive absorption), mass elimination, supervariables found by
 * hashing, dense rows (degree > 10√n) ordered last, and a postorder of the assembly tree. It is written
 * here by hand because no well-kept sparse Cholesky/ordering package exists on npm. Its cost is close to
 * O(nnz) on mesh matrices (a few milliseconds at 20k vertices), and its fill is far below reverse
 * Cuthill–McKee's on 2D meshes (see the tests and `bench/arap.bench.ts`).
 *
 * Only the pattern is read (values are ignored); the diagonal is ignored.
 *
 * @param matrix Lower triangle of a symmetric matrix (see `SparseSymmetricMatrix`).
 * @returns `perm` of length `matrix.size`: `perm[k]` is the original index eliminated k-th, i.e. the
 *   factor is of P·A·Pᵀ with row k of P·A·Pᵀ = row `perm[k]` of A. A permutation of 0..size−1.
 * @throws HoneError `BAD_ARGUMENT` when the matrix's arrays are inconsistent (a row index out of range or above the diagonal).
 * @example const perm = orderMinimumDegree(laplacian); const factor = factorLDLT(laplacian, perm);
 */
export function orderMinimumDegree(matrix: SparseSymmetricMatrix): Int32Array {
  const n = matrix.size;
  if (n === 0) return new Int32Array(0);
  const state = createAmdState(n, symmetricPatternCounts(matrix));
  fillPattern(matrix, state);
  eliminateAll(state);
  return postorderAssemblyTree(state);
}

/** Per column, the number of off-diagonal entries of A + Aᵀ; checks indices on the way. */
function symmetricPatternCounts(matrix: SparseSymmetricMatrix): Int32Array {
  const { size: n, columnStarts, rowIndices } = matrix;
  const counts = new Int32Array(n);
  for (let j = 0; j < n; j++) {
    for (let p = columnStarts[j]; p < columnStarts[j + 1]; p++) {
      const i = rowIndices[p];
      if (!(i >= j && i < n)) throw new HoneError('BAD_ARGUMENT', `entry (${i}, ${j}) is not in the lower triangle of a ${n}×${n} matrix`);
      if (i === j) continue;
      counts[i]++;
      counts[j]++;
    }
  }
  return counts;
}

/** Writes both triangles' off-diagonal pattern into the state's adjacency lists (already sized). */
function fillPattern(matrix: SparseSymmetricMatrix, state: AmdState): void {
  const { size: n, columnStarts, rowIndices } = matrix;
  const { Cp, Ci } = state;
  const next = state.next; // scratch: fill position per node, reset by the state's initialisation below
  for (let j = 0; j < n; j++) next[j] = Cp[j];
  for (let j = 0; j < n; j++) {
    for (let p = columnStarts[j]; p < columnStarts[j + 1]; p++) {
      const i = rowIndices[p];
      if (i === j) continue;
      Ci[next[i]++] = j;
      Ci[next[j]++] = i;
    }
  }
  next.fill(-1);
}

/**
 * Orders every node by a depth-first postorder of the assembly tree (parents in `Cp` as flipped ids), so
 * that each supervariable's members and each subtree are numbered contiguously.
 */
function postorderAssemblyTree(state: AmdState): Int32Array {
  const { n, Cp, nv, head, next, w } = state;
  for (let i = 0; i < n; i++) Cp[i] = -Cp[i] - 2; // un-flip: parent id, or −1 for a root
  head.fill(-1);
  for (let j = n; j >= 0; j--) {
    if (nv[j] > 0) continue; // j is an element: placed below
    next[j] = head[Cp[j]];
    head[Cp[j]] = j;
  }
  for (let e = n; e >= 0; e--) {
    if (nv[e] <= 0 || Cp[e] === -1) continue;
    next[e] = head[Cp[e]];
    head[Cp[e]] = e;
  }
  const order = new Int32Array(n + 1);
  let k = 0;
  for (let root = 0; root <= n; root++) {
    if (Cp[root] !== -1) continue;
    let top = 0;
    w[0] = root;
    while (top >= 0) {
      const p = w[top];
      const child = head[p];
      if (child === -1) {
        top--;
        order[k++] = p;
      } else {
        head[p] = next[child];
        w[++top] = child;
      }
    }
  }
  // The extra node n (the root that dense rows hang from) is numbered last: drop it.
  return order.slice(0, n);
}
