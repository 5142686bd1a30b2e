// Screenshot pixel helpers for the end-to-end tests.
import sharp from 'sharp';
import type { Page } from 'playwright-core';

export interface Shot {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
  readonly png: Buffer;
}

/** A screenshot of the page's viewport, decoded to RGBA. */
export async function shoot(page: Page): Promise<Shot> {
  const png = await page.screenshot();
  const { data, info } = await sharp(png).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
  return { width: info.width, height: info.height, data: new Uint8Array(data.buffer, data.byteOffset, data.length), png };
}

/** Mean absolute RGB difference of two shots over a square of half-size `r` around client (x, y). */
export function boxDifference(a: Shot, b: Shot, x: number, y: number, r = 8): number {
  let sum = 0;
  let n = 0;
  for (let j = Math.max(0, Math.round(y - r)); j <= Math.min(a.height - 1, Math.round(y + r)); j++) {
    for (let i = Math.max(0, Math.round(x - r)); i <= Math.min(a.width - 1, Math.round(x + r)); i++) {
      const k = 4 * (j * a.width + i);
      sum += Math.abs(a.data[k] - b.data[k]) + Math.abs(a.data[k + 1] - b.data[k + 1]) + Math.abs(a.data[k + 2] - b.data[k + 2]);
      n += 3;
    }
  }
  return n ? sum / n : 0;
}

/** RGB of one pixel. */
export function pixel(s: Shot, x: number, y: number): [number, number, number] {
  const k = 4 * (Math.round(y) * s.width + Math.round(x));
  return [s.data[k], s.data[k + 1], s.data[k + 2]];
}
