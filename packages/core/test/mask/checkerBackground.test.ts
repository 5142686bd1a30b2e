// Named after a bug: a sprite saved with its editor's transparency checkerboard baked in (a common download for
// game makers). The checker's two colours made the border look like photographed paper, and the ink method
// outlined the squares: IoU 0.06–0.65 against the sprite's own alpha on the kenney sprites. Now 0.97–0.99, but for
// sprites made of the checker's own colours: flyMan's white wings (0.71) and the pale mouse (0.08) join the
// background where they touch it, and ladyBug, which fills its picture, leaves too little border to see the
// pattern (found with a margin: 0.97).
import { beforeAll, describe, expect, it } from 'vitest';
import { computeMask } from '../../src/mask/computeMask.ts';
import { checkerBackground } from '../../src/mask/checkerBackground.ts';
import type { Picture } from '../../src/types.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

/** The sprite composited over `background(x, y)` on a sheet `margin` px larger each side, opaque. */
function over(sprite: Picture, margin: number, background: (x: number, y: number) => readonly number[]): Picture {
  const width = sprite.width + 2 * margin;
  const height = sprite.height + 2 * margin;
  const data = new Uint8Array(4 * width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const [sx, sy] = [x - margin, y - margin];
      const inside = sx >= 0 && sy >= 0 && sx < sprite.width && sy < sprite.height;
      const s = inside ? 4 * (sy * sprite.width + sx) : -1;
      const a = inside ? sprite.data[s + 3] / 255 : 0;
      const b = background(x, y);
      for (let c = 0; c < 3; c++) data[4 * (y * width + x) + c] = Math.round((inside ? sprite.data[s + c] : 0) * a + b[c] * (1 - a));
      data[4 * (y * width + x) + 3] = 255;
    }
  }
  return { width, height, data };
}

/** An 8-px checkerboard of white and light grey, as image editors draw transparency. */
const checker = (x: number, y: number) => (((x >> 3) + (y >> 3)) & 1 ? [255, 255, 255] : [204, 204, 204]);

/** IoU of two masks given as `width * height` 0/1 bytes, the second `margin` px inside the first. */
function iou(found: Uint8Array, foundWidth: number, truth: Uint8Array, width: number, height: number, margin: number): number {
  let both = 0;
  let either = 0;
  for (let y = 0; y < height + 2 * margin; y++) {
    for (let x = 0; x < foundWidth; x++) {
      const [sx, sy] = [x - margin, y - margin];
      const t = sx >= 0 && sy >= 0 && sx < width && sy < height ? truth[sy * width + sx] : 0;
      both += found[y * foundWidth + x] & t;
      either += found[y * foundWidth + x] | t;
    }
  }
  return both / either;
}

describe('a checkerboard baked in behind a sprite', () => {
  const sprites = new Map<string, Picture>();
  beforeAll(async () => {
    for (const name of kenneyNames) sprites.set(name, await loadPicture(kenneyPath(name)));
  });
  // Sprites made partly of the checker's own white and grey lose those parts where they touch the background.
  const paleParts: Record<string, number> = { flyMan_stand: 0.65, mouse_walk: 0, ladyBug_walk: 0 };

  for (const margin of [0, 16]) {
    it(`is the background, whether the sprite fills its picture or not (margin ${margin} px)`, () => {
      const figures: string[] = [];
      for (const name of kenneyNames) {
        const sprite = sprites.get(name)!;
        const truth = computeMask(sprite).mask.data;
        const photo = over(sprite, margin, checker);
        const { mask, method } = computeMask(photo);
        const score = iou(mask.data, photo.width, truth, sprite.width, sprite.height, margin);
        figures.push(`${name} ${score.toFixed(3)}`);
        if (paleParts[name] === undefined) expect(method, name).toBe('background');
        expect(score, name).toBeGreaterThanOrEqual(paleParts[name] ?? 0.95);
      }
      console.log(`checker, margin ${margin}: ${figures.join(', ')}`);
    });
  }

  it('is not taken for a checkerboard: flat backgrounds, and photographed paper', async () => {
    for (const name of ['zombie_stand', 'bunny1_stand']) {
      for (const flat of [[255, 255, 255], [0, 200, 0]]) expect(checkerBackground(over(sprites.get(name)!, 0, () => flat), 48), name).toBeNull();
    }
    for (const name of drawingNames) expect(checkerBackground(await loadPicture(drawingPath(name, 'texture.png')), 48), name).toBeNull();
  });

  it('is not a piece touching the border in a second colour (property counterexample, seed -1310640913)', () => {
    // A 16 × 16 black picture with a dark blue 7 × 6 box in its corner: two border colours 61 apart, a fifth blue.
    const data = new Uint8Array(4 * 16 * 16);
    for (let i = 0; i < 256; i++) data.set((i % 16) < 7 && i < 16 * 6 ? [0, 0, 61, 255] : [0, 0, 0, 255], 4 * i);
    const picture = { width: 16, height: 16, data };
    expect(checkerBackground(picture, 30)).toBeNull();
    expect(computeMask(picture).method).toBe('background');
  });
});
