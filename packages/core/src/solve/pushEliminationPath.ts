/**
 * One step of an up-looking factorisation's row pattern (the row's reach in the elimination tree): walks from
 * node i up the tree to the first node already marked for row k, marking each, and pushes that path on the
 * stack `pattern[top ..)` in reverse, so the stack stays in topological order. Shared by `numericLDLT`,
 * `numericLDLTHermitian` and `numericLDLTAlongside`.
 * @param i The column of an entry in row k of the (permuted) matrix.
 * @param k The row being factored; `flags[k] = k` must be set first.
 * @param parent The elimination tree (`LDLTSymbolic.parent`).
 * @param flags Per node, the last row that marked it (overwritten).
 * @param pattern The stack, `size` slots; filled downwards from `top`.
 * @param top The stack's current top.
 * @returns The new top.
 */
export function pushEliminationPath(i: number, k: number, parent: Int32Array, flags: Int32Array, pattern: Int32Array, top: number): number {
  let length = 0;
  for (; flags[i] !== k; i = parent[i]) {
    pattern[length++] = i;
    flags[i] = k;
  }
  while (length > 0) pattern[--top] = pattern[--length];
  return top;
}
