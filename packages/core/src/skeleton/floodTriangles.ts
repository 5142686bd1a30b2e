/** Scratch arrays sized to the mesh, reused across calls within one skeleton build. */
export interface FloodScratch {
  /** Per triangle: the stamp of the last flood that reached it. */
  readonly stamp: Int32Array;
  /** Triangle ids of the current flood. */
  readonly stack: Int32Array;
  /** The current stamp; bumped by each flood. */
  mark: number;
}

/**
 * Floods the triangle adjacency from `start` without entering `blocked` (-1: none); the reached triangles fill
 * `scratch.stack[0 .. count)`, in breadth-first order, and their count is returned.
 *
 * @param neighbors The mesh's `neighbors` (3 per triangle, -1 across a contour edge).
 * @param start The first triangle.
 * @param blocked A triangle the flood must not enter, or -1.
 * @param scratch Arrays sized to the triangle count; `mark` is bumped.
 * @example const count = floodTriangles(mesh.neighbors, 4, 9, scratch) // scratch.stack[0] === 4
 */
export function floodTriangles(neighbors: Int32Array, start: number, blocked: number, scratch: FloodScratch): number {
  const { stamp, stack } = scratch;
  const mark = ++scratch.mark;
  if (blocked >= 0) stamp[blocked] = mark;
  stamp[start] = mark;
  stack[0] = start;
  let count = 1;
  // The stack doubles as the output list: entries before `head` are done, those after wait.
  for (let head = 0; head < count; head++) {
    const t = stack[head];
    for (let k = 0; k < 3; k++) {
      const n = neighbors[3 * t + k];
      if (n < 0 || stamp[n] === mark) continue;
      stamp[n] = mark;
      stack[count++] = n;
    }
  }
  return count;
}
