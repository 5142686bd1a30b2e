// Test-only picture transforms for metamorphic tests, with the matching point maps.
import type { Picture } from '../../src/types.ts';

/** A picture transform and where it sends a point (pixel centres map to pixel centres). */
export interface PictureTransform {
  readonly name: string;
  apply(picture: Picture): Picture;
  mapPoint(x: number, y: number, picture: Picture): [number, number];
}

/** Pads by (dx, dy) pixels of the border colour (the top-left pixel) on the left and top. */
export function translate(dx: number, dy: number): PictureTransform {
  return {
    name: `translate(${dx}, ${dy})`,
    apply(p) {
      const width = p.width + dx + 7;
      const height = p.height + dy + 5;
      const data = new Uint8Array(width * height * 4);
      for (let i = 0; i < width * height; i++) data.set(p.data.subarray(0, 4), 4 * i);
      for (let y = 0; y < p.height; y++) data.set(p.data.subarray(4 * y * p.width, 4 * (y + 1) * p.width), 4 * ((y + dy) * width + dx));
      return { width, height, data };
    },
    mapPoint: (x, y) => [x + dx, y + dy],
  };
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
