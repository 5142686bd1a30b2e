import { labelComponents } from './labelComponents.ts';

/**
 * Clears, in place, every 8-connected piece of a 0/1 mask smaller than `fraction` of the largest piece.
 * @param mask `width * height` bytes, row-major, each 0 or 1; modified in place.
 * @param fraction Relative area below which a piece is a speck, in [0, 1].
 * @returns The number of pieces cleared.
 * @example dropSpecks(ink, w, h, 0.005) // dust and paper grain gone, strokes kept
 */
export function dropSpecks(mask: Uint8Array, width: number, height: number, fraction: number): number {
  const pieces = labelComponents(mask, width, height, 1, 8);
  let largest = 0;
  for (let i = 0; i < pieces.count; i++) largest = Math.max(largest, pieces.areas[i]);
  const minArea = fraction * largest;
  const { runs, areas } = pieces;
  let cleared = 0;
  for (let i = 0; i < pieces.count; i++) if (areas[i] < minArea) cleared++;
  if (cleared === 0) return 0;
  for (let k = 0; k < pieces.runCount; k++) {
    if (areas[runs[4 * k + 3]] >= minArea) continue;
    const row = runs[4 * k] * width;
    mask.fill(0, row + runs[4 * k + 1], row + runs[4 * k + 2]);
  }
  return cleared;
}
