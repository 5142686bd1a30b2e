import type { Mask } from '../types.ts';
import { labelComponents } from '../mask/labelComponents.ts';

/**
 * Splits a mask into one mask per 8-connected foreground piece, largest first (ties: first in raster order).
 * @param mask A 0/1 mask (image pixels, row-major) holding one or more pieces.
 * @returns One `Mask` per piece, each the size of `mask` with only that piece's pixels set; empty for an empty mask.
 * @example splitPieces(mask).length // 2 for a character and its detached hat
 */
export function splitPieces(mask: Mask): Mask[] {
  const { width, height } = mask;
  const pieces = labelComponents(mask.data, width, height, 1, 8);
  if (pieces.count <= 1) return pieces.count === 1 ? [mask] : [];
  const order = Array.from({ length: pieces.count }, (_, i) => i).sort((a, b) => pieces.areas[b] - pieces.areas[a] || a - b);
  const slot = new Int32Array(pieces.count);
  order.forEach((piece, i) => (slot[piece] = i));
  const data = order.map(() => new Uint8Array(width * height));
  const { runs } = pieces;
  for (let k = 0; k < pieces.runCount; k++) {
    const row = runs[4 * k] * width;
    data[slot[runs[4 * k + 3]]].fill(1, row + runs[4 * k + 1], row + runs[4 * k + 2]);
  }
  return data.map((d) => ({ width, height, data: d }));
}
