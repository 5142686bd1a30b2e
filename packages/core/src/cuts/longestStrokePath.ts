/**
 * The longest path through a one-pixel-wide stroke (its centre line after thinning): two breadth-first walks
 * over 8-neighbours, the second from the pixel farthest from the first, so side spurs are left out.
 * @param line `width * height` bytes, row-major, 1 = centre-line pixel.
 * @param width Width in pixels.
 * @param pixels The ids `y * width + x` of one connected stroke's centre-line pixels (≥ 1).
 * @returns The path as pixel ids from one end to the other, and its length in pixels (diagonal steps √2). Never throws.
 * @example longestStrokePath(line, w, ids).length // 57.9 for a thinned arm outline
 */
export function longestStrokePath(line: Uint8Array, width: number, pixels: readonly number[]): { path: number[]; length: number } {
  const first = walk(line, width, pixels[0]);
  const second = walk(line, width, first.far);
  const path: number[] = [];
  for (let p = second.far; p !== -1; p = second.from.get(p) ?? -1) path.push(p);
  return { path, length: second.distance.get(second.far) ?? 0 };
}

/** Dijkstra-like walk (steps 1 and √2, by BFS layers is close enough at pixel scale) from `start`. */
function walk(line: Uint8Array, width: number, start: number) {
  const distance = new Map<number, number>([[start, 0]]);
  const from = new Map<number, number>([[start, -1]]);
  const queue = [start];
  let far = start;
  for (let q = 0; q < queue.length; q++) {
    const p = queue[q];
    const d = distance.get(p)!;
    if (d > distance.get(far)!) far = p;
    for (let dy = -1; dy <= 1; dy++) {
      for (let dx = -1; dx <= 1; dx++) {
        const n = p + dy * width + dx;
        if ((dx === 0 && dy === 0) || n < 0 || n >= line.length || !line[n] || distance.has(n)) continue;
        if (Math.abs((n % width) - (p % width)) > 1) continue;
        distance.set(n, d + (dx !== 0 && dy !== 0 ? Math.SQRT2 : 1));
        from.set(n, p);
        queue.push(n);
      }
    }
  }
  return { distance, from, far };
}
