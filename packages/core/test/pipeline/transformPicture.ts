// Test-only picture transforms for metamorphic tests, with the matching point maps.
import type { Picture } from '../../src/types.ts';

/** A picture transform and where it sends a point (pixel centres map to pixel centres). */
export interface PictureTransform {
  readonly name: string;
  apply(picture: Picture): Picture;
  mapPoint(x: number, y: number, picture: Picture): [number, number];
}

/**
 * Moves the picture by (dx, dy) whole pixels on a sheet 20 × 12 pixels larger: the picture at (dx, dy), the margin
 * filled by `fill`:
 * - `'border'`: the top-left pixel's colour, a flat background (transparent for sprites, paper for generated pictures);
 * - `'mirror'`: the picture mirrored across its edges, the paper of a photographed drawing continued with its grain
 *   and lighting, so that the adaptive threshold sees the same paper (a flat margin reads as a new kind of border
 *   and makes the mask method 'auto' take the border colour as background).
 * A foreground that touches the picture's edge is continued too (mirrored) or cut (border): no fill can say what
 * lies beyond the frame, so such a piece changes near the edge either way.
 */
export function translate(dx: number, dy: number, fill: 'border' | 'mirror' = 'border'): PictureTransform {
  return {
    name: `translate(${dx}, ${dy})${fill === 'mirror' ? ' mirrored' : ''}`,
    apply(p) {
      const width = p.width + dx + 7;
      const height = p.height + dy + 5;
      const data = new Uint8Array(width * height * 4);
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          const inside = x >= dx && y >= dy && x - dx < p.width && y - dy < p.height;
          if (!inside && fill === 'border') {
            data.set(p.data.subarray(0, 4), 4 * (y * width + x));
            continue;
          }
          const i = 4 * (reflect(y - dy, p.height) * p.width + reflect(x - dx, p.width));
          data.set(p.data.subarray(i, i + 4), 4 * (y * width + x));
        }
      }
      return { width, height, data };
    },
    mapPoint: (x, y) => [x + dx, y + dy],
  };
}

/** Index i reflected into [0, n) across the edges (… 1 0 | 0 1 … n−1 | n−1 n−2 …). */
function reflect(i: number, n: number): number {
  for (;;) {
    if (i < 0) i = -i - 1;
    else if (i >= n) i = 2 * n - i - 1;
    else return i;
  }
}

/** Turns the picture 90° clockwise on screen: pixel (x, y) goes to (H − 1 − y, x). */
export const rotate90: PictureTransform = {
  name: 'rotate 90°',
  apply(p) {
    const width = p.height;
    const height = p.width;
    const data = new Uint8Array(width * height * 4);
    for (let y = 0; y < p.height; y++) {
      for (let x = 0; x < p.width; x++) data.set(p.data.subarray(4 * (y * p.width + x), 4 * (y * p.width + x) + 4), 4 * (x * width + (p.height - 1 - y)));
    }
    return { width, height, data };
  },
  mapPoint: (x, y, p) => [p.height - 1 - y, x],
};

/** Scales ×2 by nearest neighbour: pixel centre (x, y) goes to (2x + 0.5, 2y + 0.5). */
export const scale2: PictureTransform = {
  name: 'scale ×2',
  apply(p) {
    const width = p.width * 2;
    const height = p.height * 2;
    const data = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) data.set(p.data.subarray(4 * ((y >> 1) * p.width + (x >> 1)), 4 * ((y >> 1) * p.width + (x >> 1)) + 4), 4 * (y * width + x));
    }
    return { width, height, data };
  },
  mapPoint: (x, y) => [2 * x + 0.5, 2 * y + 0.5],
};
