import type { Picture } from '../types.ts';
import { encodePng } from './encodePng.ts';

/**
 * Encodes each frame as its own lossless RGBA PNG (the CLI writes them as OUT-0001.png, OUT-0002.png, ...).
 * @param frames Straight RGBA pictures.
 * @returns One PNG's bytes per frame, in order.
 * @example encodePngSequence(frames).length === frames.length
 */
export function encodePngSequence(frames: readonly Picture[]): Uint8Array[] {
  return frames.map(encodePng);
}
