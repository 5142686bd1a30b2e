import sharp from 'sharp';
import type { Picture } from '@hone/core';

/** Encodes an RGBA picture as PNG bytes. */
export async function encodePng(picture: Picture): Promise<Uint8Array> {
  return sharp(Buffer.from(picture.data.buffer, picture.data.byteOffset, picture.data.byteLength), {
    raw: { width: picture.width, height: picture.height, channels: 4 },
  })
    .png()
    .toBuffer();
}
