import UPNG from 'upng-js';
import type { Picture } from '../types.ts';
import { rgbaBuffer } from './rgbaBuffer.ts';

/**
 * Encodes a picture as a lossless RGBA PNG (upng-js, pure).
 * @param picture Straight RGBA.
 * @returns PNG bytes.
 * @example const png = encodePng(frame)
 */
export function encodePng(picture: Picture): Uint8Array {
  return new Uint8Array(UPNG.encode([rgbaBuffer(picture)], picture.width, picture.height, 0, undefined, true));
}
