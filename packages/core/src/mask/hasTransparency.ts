import type { Picture } from '../types.ts';

/**
 * True when some pixel is more transparent than opaque (alpha ≤ 127): the picture's alpha is real
 * and can be the mask. Stops at the first such pixel.
 * @example hasTransparency(sprite) // true for a PNG sprite, false for a photo
 */
export function hasTransparency(picture: Picture): boolean {
  const { data } = picture;
  for (let j = 3; j < data.length; j += 4) if (data[j] < 128) return true;
  return false;
}
