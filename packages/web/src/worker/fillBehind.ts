import { pushPullFill } from '../../../core/src/render/pushPullFill.ts';
import type { Picture } from '../../../core/src/types.ts';

/**
 * What lies behind the character, for an opaque picture: inside its outline (widened to take the ink
 * line along) the pixels are filled smoothly from the paper around them (core's push-pull fill);
 * everywhere else the result is transparent, so the page lays it over the full-resolution picture.
 * @param picture The analysed picture, straight RGBA.
 * @param polygon The outer polygon `[x0, y0, ...]` in the same picture's pixels.
 */
export function fillBehind(picture: Picture, polygon: Float64Array): ImageBitmap {
  const { width, height } = picture;
  const canvas = new OffscreenCanvas(width, height);
  const g = canvas.getContext('2d', { willReadFrequently: true })!;
  g.beginPath();
  for (let i = 0; i < polygon.length; i += 2) g.lineTo(polygon[i], polygon[i + 1]);
  g.closePath();
  g.fillStyle = g.strokeStyle = '#000';
  g.lineJoin = 'round';
  g.lineWidth = Math.max(4, 0.008 * Math.max(width, height));
  g.fill();
  g.stroke();
  const cover = g.getImageData(0, 0, width, height).data;
  const hole = new Uint8Array(width * height);
  const known = new Uint8Array(width * height);
  for (let i = 0; i < hole.length; i++) {
    hole[i] = cover[4 * i + 3] > 0 ? 1 : 0;
    known[i] = hole[i] ^ 1;
  }
  const data = new Uint8ClampedArray(picture.data);
  pushPullFill(data, width, height, known, hole);
  for (let i = 0; i < hole.length; i++) data[4 * i + 3] = hole[i] ? 255 : 0;
  g.clearRect(0, 0, width, height);
  g.putImageData(new ImageData(data, width, height), 0, 0);
  return canvas.transferToImageBitmap();
}
