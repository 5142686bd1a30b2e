// Small dense references for the sparse solver tests.
import type { SparseSymmetricMatrix } from '../../src/types.ts';

/** The full dense n×n matrix (row-major) of a lower-triangle sparse symmetric one. */
export function toDense(m: SparseSymmetricMatrix): Float64Array {
  const n = m.size;
  const a = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    for (let p = m.columnStarts[j]; p < m.columnStarts[j + 1]; p++) {
      const i = m.rowIndices[p];
      a[i * n + j] += m.values[p];
      if (i !== j) a[j * n + i] += m.values[p];
    }
  }
  return a;
}

/** Solves a dense system by Gaussian elimination with partial pivoting (a copy is made). */
export function denseSolve(matrix: Float64Array, rhs: Float64Array): Float64Array {
  const n = rhs.length;
  const a = Float64Array.from(matrix);
  const x = Float64Array.from(rhs);
  for (let k = 0; k < n; k++) {
    let pivot = k;
    for (let i = k + 1; i < n; i++) if (Math.abs(a[i * n + k]) > Math.abs(a[pivot * n + k])) pivot = i;
    for (let j = 0; j < n; j++) [a[k * n + j], a[pivot * n + j]] = [a[pivot * n + j], a[k * n + j]];
    [x[k], x[pivot]] = [x[pivot], x[k]];
    for (let i = k + 1; i < n; i++) {
      const f = a[i * n + k] / a[k * n + k];
      for (let j = k; j < n; j++) a[i * n + j] -= f * a[k * n + j];
      x[i] -= f * x[k];
    }
  }
  for (let k = n - 1; k >= 0; k--) {
    let s = x[k];
    for (let j = k + 1; j < n; j++) s -= a[k * n + j] * x[j];
    x[k] = s / a[k * n + k];
  }
  return x;
}

/** Reverse Cuthill–McKee ordering (BFS from a minimum-degree node, neighbours by increasing degree), reversed. */
export function reverseCuthillMcKee(m: SparseSymmetricMatrix): Int32Array {
  const n = m.size;
  const adjacency: number[][] = Array.from({ length: n }, () => []);
  for (let j = 0; j < n; j++) {
    for (let p = m.columnStarts[j]; p < m.columnStarts[j + 1]; p++) {
      const i = m.rowIndices[p];
      if (i !== j) {
        adjacency[i].push(j);
        adjacency[j].push(i);
      }
    }
  }
  const seen = new Uint8Array(n);
  const order: number[] = [];
  while (order.length < n) {
    let start = -1;
    for (let v = 0; v < n; v++) if (!seen[v] && (start < 0 || adjacency[v].length < adjacency[start].length)) start = v;
    seen[start] = 1;
    for (let head = order.push(start) - 1; head < order.length; head++) {
      const next = adjacency[order[head]].filter((w) => !seen[w]).sort((a, b) => adjacency[a].length - adjacency[b].length);
      for (const w of next) {
        seen[w] = 1;
        order.push(w);
      }
    }
  }
  return Int32Array.from(order.reverse());
}
