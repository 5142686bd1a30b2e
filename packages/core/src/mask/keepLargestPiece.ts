import { labelComponents } from './labelComponents.ts';

/** The piece that `keepLargestPiece` kept. */
export interface KeptPiece {
  /** Its area in pixels (0 when the mask was empty). */
  readonly area: number;
  /** How many horizontal runs of pixels make it up (area / runs is its mean run length). */
  readonly runs: number;
}

/**
 * Keeps only the largest 8-connected piece of a 0/1 mask, in place: every other piece is cleared.
 * @param mask `width * height` bytes, row-major, each 0 or 1; modified in place.
 * @example keepLargestPiece(mask.data, mask.width, mask.height).area // specks gone
 */
export function keepLargestPiece(mask: Uint8Array, width: number, height: number): KeptPiece {
  const pieces = labelComponents(mask, width, height, 1, 8);
  if (pieces.count === 0) return { area: 0, runs: 0 };
  let best = 0;
  for (let i = 1; i < pieces.count; i++) if (pieces.areas[i] > pieces.areas[best]) best = i;
  const { runs } = pieces;
  let kept = 0;
  for (let k = 0; k < pieces.runCount; k++) {
    if (runs[4 * k + 3] === best) {
      kept++;
      continue;
    }
    const row = runs[4 * k] * width;
    mask.fill(0, row + runs[4 * k + 1], row + runs[4 * k + 2]);
  }
  return { area: pieces.areas[best], runs: kept };
}
