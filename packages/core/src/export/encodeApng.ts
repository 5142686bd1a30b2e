import UPNG from 'upng-js';
import type { Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import { rgbaBuffer } from './rgbaBuffer.ts';

/**
 * Encodes frames as an animated PNG with full 8-bit alpha, lossless (upng-js), looping forever.
 * @param frames Straight RGBA pictures, all the same size.
 * @param fps Frames per second (> 0); each frame's delay is 1000 / fps ms.
 * @returns APNG bytes (a plain PNG when there is one frame).
 * @throws HoneError `BAD_ARGUMENT` for no frames, frames of different sizes or fps ≤ 0.
 * @example const apng = encodeApng(frames, 24)
 */
export function encodeApng(frames: readonly Picture[], fps: number): Uint8Array {
  if (frames.length === 0) throw new HoneError('BAD_ARGUMENT', 'no frames to encode');
  if (!(fps > 0)) throw new HoneError('BAD_ARGUMENT', `fps ${fps} is not positive`);
  const { width, height } = frames[0];
  if (frames.some((f) => f.width !== width || f.height !== height)) throw new HoneError('BAD_ARGUMENT', 'frames differ in size');
  const delays = frames.map(() => Math.round(1000 / fps));
  return new Uint8Array(UPNG.encode(frames.map(rgbaBuffer), width, height, 0, frames.length > 1 ? delays : undefined, true));
}
