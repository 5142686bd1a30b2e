import { describe, expect, it } from 'vitest';
import sharp from 'sharp';
import UPNG from 'upng-js';
import type { Picture } from '../../src/types.ts';
import { encodeGif } from '../../src/export/encodeGif.ts';
import { encodeApng } from '../../src/export/encodeApng.ts';
import { encodePngSequence } from '../../src/export/encodePngSequence.ts';
import { encodeSpriteSheet } from '../../src/export/encodeSpriteSheet.ts';
import { renderFrame } from '../../src/export/renderFrame.ts';
import { fitLayout } from '../../src/export/fitLayout.ts';

/** A 24×16 frame: transparent, with an opaque square at x0 and a half-transparent pixel. */
function frame(x0: number): Picture {
  const w = 24, h = 16;
  const data = new Uint8Array(w * h * 4);
  for (let y = 4; y < 12; y++) for (let x = x0; x < x0 + 8; x++) data.set([200, 40, 30, 255], 4 * (y * w + x));
  data.set([10, 20, 250, 128], 4 * (1 * w + 1));
  return { width: w, height: h, data };
}
const frames = [frame(0), frame(6), frame(12)];

describe('encoders', () => {
  it('GIF: sharp reads 3 pages of 24×16, the square moves, transparency kept', async () => {
    const gif = encodeGif(frames, { fps: 10 });
    const meta = await sharp(gif, { animated: true }).metadata();
    expect(meta).toMatchObject({ format: 'gif', pages: 3, width: 24, pageHeight: 16, loop: 0 });
    expect(meta.delay).toEqual([100, 100, 100]);
    const { data } = await sharp(gif, { animated: true }).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
    const at = (page: number, x: number, y: number) => Array.from(data.subarray(4 * ((page * 16 + y) * 24 + x), 4 * ((page * 16 + y) * 24 + x) + 4));
    expect(at(0, 2, 6)).toEqual([200, 40, 30, 255]);
    expect(at(0, 20, 6)[3]).toBe(0);
    expect(at(2, 2, 6)[3]).toBe(0);
    expect(at(2, 14, 6)).toEqual([200, 40, 30, 255]);
    expect(at(0, 1, 1)[3]).toBe(255); // alpha 128 counts as opaque in 1-bit GIF transparency
  });

  it('APNG: upng-js decodes 3 frames identical to the input, with 8-bit alpha', () => {
    const apng = encodeApng(frames, 12.5);
    const decoded = UPNG.decode(apng);
    expect(decoded.frames).toHaveLength(3);
    expect(decoded.frames.map((f) => f.delay)).toEqual([80, 80, 80]);
    const rgba = UPNG.toRGBA8(decoded).map((b) => new Uint8Array(b));
    rgba.forEach((f, i) => expect(Array.from(f)).toEqual(Array.from(frames[i].data)));
    expect(rgba[0][4 * 25 + 3]).toBe(128);
  });

  it('PNG sequence and sprite sheet: every frame back, TexturePacker hash atlas', async () => {
    const pngs = encodePngSequence(frames);
    expect(pngs).toHaveLength(3);
    const { data } = await sharp(pngs[1]).raw().toBuffer({ resolveWithObject: true });
    expect(Array.from(data)).toEqual(Array.from(frames[1].data));
    const sheet = encodeSpriteSheet(frames, { name: 'walk', image: 'walk.png', fps: 10 });
    expect(sheet.atlas.meta).toMatchObject({ image: 'walk.png', format: 'RGBA8888', size: { w: 48, h: 32 }, scale: '1' });
    expect(sheet.atlas.animations.walk).toEqual(['walk-0000', 'walk-0001', 'walk-0002']);
    expect(sheet.atlas.frames['walk-0002']).toMatchObject({ frame: { x: 0, y: 16, w: 24, h: 16 }, rotated: false, trimmed: false, sourceSize: { w: 24, h: 16 } });
    const decoded = await sharp(sheet.png).raw().toBuffer({ resolveWithObject: true });
    expect(decoded.info).toMatchObject({ width: 48, height: 32, channels: 4 });
    const px = (x: number, y: number) => Array.from(decoded.data.subarray(4 * (y * 48 + x), 4 * (y * 48 + x) + 4));
    expect(px(24 + 6, 4)).toEqual([200, 40, 30, 255]); // frame 1's square starts at x = 6
    expect(px(12, 16 + 4)).toEqual([200, 40, 30, 255]); // frame 2's at x = 12, one row down
  });
});

describe('renderFrame', () => {
  // A 40×40 texture: an opaque blue disc; its transparent texels are RED, which must never show.
  const size = 40;
  const texture = { width: size, height: size, data: new Uint8Array(size * size * 4) };
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
    const inside = Math.hypot(x - 20, y - 20) < 15;
    texture.data.set(inside ? [20, 40, 220, 255] : [255, 0, 0, 0], 4 * (y * size + x));
  }
  const rest = new Float64Array([0, 0, 39, 0, 39, 39, 0, 39]);
  const triangles = new Uint32Array([0, 1, 2, 0, 2, 3]);

  it('at rest, scale 1, no supersampling, reproduces the texture exactly', () => {
    const layout = { width: size, height: size, scale: 1, offsetX: 0, offsetY: 0 };
    const out = renderFrame(texture, rest, rest, triangles, layout, { supersample: 1 });
    expect(Array.from(out.data)).toEqual(Array.from(texture.data).map((v, i) => (i % 4 === 3 || texture.data[i - (i % 4) + 3] > 0 ? v : 0)));
  });

  it('antialiases, composites premultiplied (no red fringe), honours background and size', () => {
    const layout = fitLayout([0, 0, 39, 39], { width: 97, height: 97, margin: 0 });
    const out = renderFrame(texture, rest, rest, triangles, layout, { supersample: 4 });
    const alphas = new Set<number>();
    for (let i = 0; i < out.data.length; i += 4) {
      alphas.add(out.data[i + 3]);
      if (out.data[i + 3] > 0) expect(out.data[i]).toBeLessThan(40); // never red
    }
    expect(alphas.size).toBeGreaterThan(8); // edge pixels get partial coverage
    const white = renderFrame(texture, rest, rest, triangles, layout, { supersample: 4, background: [255, 255, 255] });
    expect(white.width).toBe(97);
    for (let i = 0; i < white.data.length; i += 4) {
      expect(white.data[i + 3]).toBe(255);
      // Blue over white: red and green fall together, never above white, never red-tinted.
      expect(Math.abs(white.data[i] - white.data[i + 1])).toBeLessThan(30);
    }
    expect(Array.from(white.data.subarray(0, 4))).toEqual([255, 255, 255, 255]);
  });
});
