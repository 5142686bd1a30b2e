import { beforeAll, describe, expect, it } from 'vitest';
import sharp from 'sharp';
import { buildRig, type Rig } from '../../src/index.ts';
import { buildPuppet, type Puppet } from '../../src/animate/buildPuppet.ts';
import { createMotion } from '../../src/animate/createMotion.ts';
import { posedFrames } from '../../src/export/posedFrames.ts';
import { cutoutTexture } from '../../src/export/cutoutTexture.ts';
import { renderFrame } from '../../src/export/renderFrame.ts';
import { encodeGif } from '../../src/export/encodeGif.ts';
import type { FrameLayout } from '../../src/export/fitLayout.ts';
import type { Picture } from '../../src/types.ts';
import { drawingPath, loadPicture } from '../helpers/loadPicture.ts';

let rig: Rig;
let puppet: Puppet;
let texture: Picture;
let posed: Float64Array;
let reference: Float64Array;

beforeAll(async () => {
  const picture = await loadPicture(drawingPath('char1', 'texture.png'));
  rig = buildRig(picture);
  puppet = buildPuppet(rig, { deformation: 'rigid' });
  texture = cutoutTexture(picture, rig.mask!);
  const { animation } = createMotion('wave', rig.skeleton, puppet.hierarchy, { fps: 4, duration: 1 });
  const frames = posedFrames(puppet, animation);
  posed = frames.vertices[1];
  reference = frames.references[1];
});

describe('renderFrame (the layers drawn over the character\'s box only)', () => {
  it('is translation-equivariant: a bigger frame with the character moved by whole pixels holds the same pixels (±1)', () => {
    for (const [ss, background] of [[2, [255, 255, 255]], [1, 'transparent'], [3, 'transparent']] as const) {
      // The small frame holds the whole posed character (about 260 × 300 at half size), so outside it is background.
      const small: FrameLayout = { width: 330, height: 350, scale: 0.5, offsetX: 30, offsetY: 20 };
      const big: FrameLayout = { width: 403, height: 427, scale: 0.5, offsetX: 30 + 41, offsetY: 20 + 29 };
      const a = renderFrame(texture, puppet.mesh.vertices, posed, puppet.mesh.triangles, small, { background, supersample: ss }, reference);
      const b = renderFrame(texture, puppet.mesh.vertices, posed, puppet.mesh.triangles, big, { background, supersample: ss }, reference);
      let inside = 0;
      for (let y = 0; y < big.height; y++) {
        for (let x = 0; x < big.width; x++) {
          const sx = x - 41, sy = y - 29;
          const got = Array.from(b.data.subarray(4 * (y * big.width + x), 4 * (y * big.width + x) + 4));
          const want = sx >= 0 && sy >= 0 && sx < small.width && sy < small.height
            ? Array.from(a.data.subarray(4 * (sy * small.width + sx), 4 * (sy * small.width + sx) + 4))
            : background === 'transparent' ? [0, 0, 0, 0] : [...background, 255];
          // Texture coordinates are computed from each triangle's box corner, so a shift may round a channel by 1.
          if (got.some((v, i) => Math.abs(v - want[i]) > 1)) throw new Error(`ss ${ss}: pixel (${x}, ${y}) is ${got}, want ${want}`);
          if (want[3] === 255 && (want[0] !== 255 || background === 'transparent')) inside++;
        }
      }
      expect(inside).toBeGreaterThan(10_000);
    }
  });

  it('a character partly outside the frame is clipped, not shifted (the box clamps to the frame)', () => {
    const layout: FrameLayout = { width: 120, height: 90, scale: 0.5, offsetX: -60, offsetY: -80 };
    const whole: FrameLayout = { width: 400, height: 400, scale: 0.5, offsetX: 0, offsetY: 0 };
    const a = renderFrame(texture, puppet.mesh.vertices, posed, puppet.mesh.triangles, layout, {}, reference);
    const b = renderFrame(texture, puppet.mesh.vertices, posed, puppet.mesh.triangles, whole, {}, reference);
    for (let y = 0; y < layout.height; y++) {
      for (let x = 0; x < layout.width; x++) {
        const o = 4 * (y * layout.width + x), q = 4 * ((y + 80) * whole.width + x + 60);
        expect(Array.from(a.data.subarray(o, o + 4))).toEqual(Array.from(b.data.subarray(q, q + 4)));
      }
    }
  });
});

describe('encodeGif with one shared palette', () => {
  it('writes the palette once (global colour table) and sharp decodes every frame close to its picture', async () => {
    const layout: FrameLayout = { width: 200, height: 240, scale: 0.4, offsetX: 0, offsetY: 0 };
    const frames = [0, 1].map(() => renderFrame(texture, puppet.mesh.vertices, posed, puppet.mesh.triangles, layout, { background: [255, 255, 255] }, reference));
    const gif = encodeGif(frames, { fps: 4 });
    // Header (6) + logical screen descriptor (7), its packed byte's top bit = a global colour table follows.
    expect(gif[10] & 0x80).toBe(0x80);
    // Smaller than the same frames each with its own copy of the palette.
    expect(gif.length).toBeLessThan(encodeGif(frames, { fps: 4, palette: 'frame' }).length);
    const meta = await sharp(gif, { animated: true }).metadata();
    expect(meta.pages).toBe(2);
    const page = await sharp(gif, { page: 1 }).ensureAlpha().raw().toBuffer();
    let total = 0;
    for (let i = 0; i < page.length; i += 4) for (let c = 0; c < 3; c++) total += Math.abs(page[i + c] - frames[1].data[i + c]);
    expect(total / (page.length / 4 * 3)).toBeLessThan(4); // mean error per channel of 256 quantised colours
  });
});
