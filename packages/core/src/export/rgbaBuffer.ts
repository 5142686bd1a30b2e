import type { Picture } from '../types.ts';

/**
 * A picture's RGBA bytes as an ArrayBuffer of their own (upng-js reads whole buffers, not views).
 * @example UPNG.encode([rgbaBuffer(frame)], frame.width, frame.height, 0)
 */
export function rgbaBuffer(picture: Picture): ArrayBuffer {
  const { data } = picture;
  return data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) as ArrayBuffer;
}
