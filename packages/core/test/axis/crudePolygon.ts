// Test-only fallback polygon of a mask (used only when the real contour/polygon steps fail or are
// missing): the largest 4-connected piece, cleaned into one simple region, outlined on pixel corners.
import type { Contour, Mask } from '../../src/types.ts';
import { cellOutline, cleanCells } from '../triangulate/shapes.ts';

export function crudePolygon(mask: Mask): Contour {
  const { width, height, data } = mask;
  const label = new Int32Array(width * height).fill(-1);
  let best = -1;
  let bestSize = 0;
  const stack: number[] = [];
  for (let s = 0; s < data.length; s++) {
    if (!data[s] || label[s] >= 0) continue;
    let size = 0;
    label[s] = s;
    stack.push(s);
    while (stack.length) {
      const i = stack.pop()!;
      size++;
      const x = i % width;
      for (const j of [x > 0 ? i - 1 : -1, x + 1 < width ? i + 1 : -1, i - width, i + width]) {
        if (j >= 0 && j < data.length && data[j] && label[j] < 0) (label[j] = s), stack.push(j);
      }
    }
    if (size > bestSize) (bestSize = size), (best = s);
  }
  return cellOutline(cleanCells({ width, height, cells: data }, best), 1, 0);
}
