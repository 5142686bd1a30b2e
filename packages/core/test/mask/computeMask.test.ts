import { describe, it, expect, beforeAll } from 'vitest';
import fc from 'fast-check';
import sharp from 'sharp';
import type { Picture } from '../../src/types.ts';
import { computeMask } from '../../src/mask/computeMask.ts';
import { isHoneError } from '../../src/errors.ts';
import { morphology } from '../../src/mask/morphology.ts';
import { fillHoles } from '../../src/mask/fillHoles.ts';
import { drawingNames, drawingPath, kenneyNames, kenneyPath, loadMask, loadPicture } from '../helpers/loadPicture.ts';
import { alphaReference, flatPicture, holeCount, iou, paint, pieceCount, random, shapeMask } from './helpers.ts';

/** Expects `run` to throw a HoneError with `code` and a one-line message. */
function expectHoneError(run: () => unknown, code: string): string {
  try {
    run();
  } catch (e) {
    expect(isHoneError(e)).toBe(true);
    expect((e as { code: string }).code).toBe(code);
    const message = (e as Error).message;
    expect(message).not.toMatch(/\n/);
    expect(message.length).toBeGreaterThan(10);
    return message;
  }
  throw new Error(`expected HoneError ${code}, nothing was thrown`);
}

/** A stick-figure-like silhouette: head, body, arms, legs (one 8-connected piece). */
function figureShape(w: number, h: number): Uint8Array {
  const s = w / 256;
  return shapeMask(w, h, (x, y) => {
    const X = x / s, Y = y / s;
    const head = (X - 128) ** 2 + (Y - 50) ** 2 < 26 ** 2;
    const body = X > 105 && X < 151 && Y > 72 && Y < 162;
    const arms = Y > 80 && Y < 95 && X > 50 && X < 206;
    const legs = Y >= 162 && Y < 237 && ((X > 105 && X < 122) || (X > 134 && X < 151));
    return head || body || arms || legs;
  });
}

/** The larger side of the bounding box of a 0/1 mask. */
function boxSize(mask: Uint8Array, w: number, h: number): number {
  let x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const x = i % w, y = (i / w) | 0;
    x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
  }
  return Math.max(x1 - x0 + 1, y1 - y0 + 1);
}

/** Scatters `count` specks (1–3 px squares) of `rgba` at least 6 px away from `shape`. */
function addSpecks(picture: Picture, shape: Uint8Array, count: number, rgba: readonly number[], seed: number): void {
  const { width: w, height: h } = picture;
  const rand = random(seed);
  let placed = 0;
  while (placed < count) {
    const x = Math.floor(rand() * (w - 3)), y = Math.floor(rand() * (h - 3)), size = 1 + Math.floor(rand() * 3);
    let near = false;
    for (let dy = -6; dy < size + 6 && !near; dy++) for (let dx = -6; dx < size + 6; dx++) {
      const xx = x + dx, yy = y + dy;
      if (xx >= 0 && yy >= 0 && xx < w && yy < h && shape[yy * w + xx]) { near = true; break; }
    }
    if (near) continue;
    for (let dy = 0; dy < size; dy++) for (let dx = 0; dx < size; dx++) (picture.data as Uint8Array).set(rgba, 4 * ((y + dy) * w + x + dx));
    placed++;
  }
}

describe('computeMask on the Animated Drawings photos (ink)', () => {
  const scores: Record<string, number> = {};
  beforeAll(async () => {
    for (const name of drawingNames) {
      const picture = await loadPicture(drawingPath(name, 'texture.png'));
      const hand = await loadMask(drawingPath(name, 'mask.png'));
      const { mask, method } = computeMask(picture);
      expect(method).toBe('ink');
      expect(pieceCount(mask.data, mask.width, mask.height)).toBe(1);
      expect(holeCount(mask.data, mask.width, mask.height)).toBe(0);
      scores[name] = iou(mask.data, hand.data);
    }
    const mean = Object.values(scores).reduce((a, b) => a + b, 0) / drawingNames.length;
    console.log(`mask IoU vs hand-made mask.png: ${drawingNames.map((n) => `${n} ${scores[n].toFixed(4)}`).join(', ')}; mean ${mean.toFixed(4)}`);
  });

  it('reaches IoU >= 0.96 on average', () => {
    const mean = Object.values(scores).reduce((a, b) => a + b, 0) / drawingNames.length;
    expect(mean).toBeGreaterThanOrEqual(0.96);
  });

  it.each(drawingNames)('%s has IoU >= 0.92', (name) => {
    expect(scores[name]).toBeGreaterThanOrEqual(0.92);
  });
});

describe('computeMask on the drawings photographed at another resolution (metamorphic)', () => {
  it.each([0.5, 2])('at scale %d the IoU stays >= 0.94 each and >= 0.955 on average', async (scale) => {
    const scores: string[] = [];
    let sum = 0;
    for (const name of drawingNames) {
      const meta = await sharp(drawingPath(name, 'texture.png')).metadata();
      const w = Math.round(meta.width! * scale), h = Math.round(meta.height! * scale);
      const texture = await sharp(drawingPath(name, 'texture.png')).resize(w, h).ensureAlpha().raw().toBuffer();
      const hand = await sharp(drawingPath(name, 'mask.png')).resize(w, h).greyscale().raw().toBuffer();
      const ref = Uint8Array.from(hand, (v) => (v > 127 ? 1 : 0));
      const { mask } = computeMask({ width: w, height: h, data: new Uint8Array(texture) });
      const v = iou(mask.data, ref);
      expect(v).toBeGreaterThanOrEqual(0.94);
      sum += v;
      scores.push(`${name} ${v.toFixed(4)}`);
    }
    console.log(`mask IoU at scale ${scale}: ${scores.join(', ')}; mean ${(sum / 4).toFixed(4)}`);
    expect(sum / 4).toBeGreaterThanOrEqual(0.955);
  });
});

// Bug: a dim photo's paper grain is faint, and under the paper-spread threshold the border was taken for a flat
// colour: char3 at 0.4–0.6 of its brightness and char4 at 0.3–0.5 gave IoU 0.46–0.78 and skeletons of 0–7 ends.
describe('computeMask on the drawings photographed darker or brighter (metamorphic)', () => {
  /** Each drawing with its red, green and blue times `factor` (clipped at 255): the method and IoU of its mask. */
  async function atBrightness(factor: number, floor: number): Promise<string> {
    const scores: string[] = [];
    for (const name of drawingNames) {
      const picture = await loadPicture(drawingPath(name, 'texture.png'));
      const data = Uint8Array.from(picture.data, (v, i) => (i % 4 === 3 ? v : Math.min(255, Math.round(v * factor))));
      const hand = await loadMask(drawingPath(name, 'mask.png'));
      const { mask, method } = computeMask({ ...picture, data });
      expect(method, name).toBe('ink');
      const v = iou(mask.data, hand.data);
      expect(v, name).toBeGreaterThanOrEqual(floor);
      scores.push(`${name} ${v.toFixed(4)}`);
    }
    return scores.join(', ');
  }

  it.each([0.3, 0.45, 0.6])('at %d of the brightness the method stays ink and the IoU >= 0.95 each', async (factor) => {
    console.log(`mask IoU at ${factor} of the brightness: ${await atBrightness(factor, 0.95)}`);
  });

  // Bug: overexposed, the paper clips to flat white and the border reads as a flat colour. The background method then
  // kept the ink and lost the paper inside it: at ×1.6 char3 0.92 and char4 0.58, at ×2 char1 0.40 (its outline) and
  // char3 0.85 (paper through the crayon). Now drawn strokes with a photo's grain on clipped paper go to the ink method.
  // (At ×2.5 char2's faint 2-px strokes clip away in places, and no method finds its hand: 0.40.)
  it.each([1.6, 2])('brightened ×%d (paper clipped to white) the method is ink and the IoU >= 0.9 each', async (factor) => {
    console.log(`mask IoU brightened ×${factor}: ${await atBrightness(factor, 0.9)}`);
  });

  // Counterexample met: adventurer_jump touches its frame, and on blue saved as JPEG (90, 75) the ringing round it
  // on the border looked like grain (IoU 0.93 → 0.65 with the ink method); the grain test now leaves out border
  // pixels within 8 px of the sprite.
  it('keeps a flat colour saved as JPEG a flat background (the grain test needs grain away from the character)', async () => {
    const cases = [...kenneyNames.slice(0, 4).map((name) => [name, '#c8c8c8', 40] as const), ['adventurer_jump', '#3c8cdc', 90] as const, ['adventurer_jump', '#3c8cdc', 75] as const];
    for (const [name, colour, quality] of cases) {
      const sprite = sharp(kenneyPath(name)).flatten({ background: colour }).jpeg({ quality });
      const { data, info } = await sharp(await sprite.toBuffer()).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
      const { method } = computeMask({ width: info.width, height: info.height, data: new Uint8Array(data) });
      expect(method, `${name} on ${colour}, JPEG ${quality}`).toBe('background');
    }
  });
});

describe('computeMask on sprites saved as JPEG', () => {
  // Counterexample met: ladyBug_walk (61×34) covers most of its border, so saved as JPEG on white the channels'
  // medians gave an off-white 34 from white and it was read as paper (IoU 0.32); mouse_walk (58×35) at JPEG 90 on
  // white was read as a dim photo's grain (IoU 0.44). Now the border's commonest colour stands in, and small
  // pictures are held to more before they are paper.
  it('finds every sprite saved as JPEG on white, near-white or black on that colour, small ones cropped tight too', async () => {
    const low: string[] = [];
    const wrong: string[] = [];
    // (Other flat colours are tested above; on a colour of its own, a sprite cannot be told from it: mouse_walk on
    // grey. Still missed: ladyBug_walk on saturated blue at JPEG 75, whose ringing is 106 from the blue.)
    for (const colour of ['#ffffff', '#f4f4f4', '#000000']) {
      for (const quality of [95, 75]) {
        for (const name of kenneyNames) {
          const jpeg = await sharp(kenneyPath(name)).flatten({ background: colour }).jpeg({ quality }).toBuffer();
          const { data, info } = await sharp(jpeg).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
          const { mask, method } = computeMask({ width: info.width, height: info.height, data: new Uint8Array(data) });
          if (method !== 'background') wrong.push(`${name} on ${colour}, JPEG ${quality}: ${method}`);
          const score = iou(mask.data, alphaReference(await loadPicture(kenneyPath(name))));
          // flyMan's wings and spikeMan's spikes are nearly the background's colour on white and near-white.
          if (score < 0.9) low.push(`${name} on ${colour} ${score.toFixed(2)}`);
        }
      }
    }
    console.log(`sprites as JPEG on white, near-white, black: ${wrong.length} read as something else (${wrong.join(', ')}); IoU under 0.9: ${low.join(', ')}`);
    expect(wrong).toEqual([]);
    expect(low.every((l) => /^(flyMan_stand on #ffffff|flyMan_stand on #f4f4f4|spikeMan_walk1 on #f4f4f4)/.test(l)), low.join(', ')).toBe(true);
  });
});

// Bug: ladyBug_walk enlarged ×3 or ×4 and saved as JPEG on white covers about half its border, and the border's
// medians landed a few levels off white, (255, 254, 251): too far for the border to count as flat, so its ringing was
// read as a dim photo's grain and the ink method took the bug's outline (IoU 0.31). Now the border's commonest colour
// stands in when it is flat where the medians are not. And a sprite's wide body keeps it from the test for a drawing on
// paper clipped white, which JPEG ringing would otherwise pass.
it('finds every sprite enlarged ×3 and ×4 and saved as JPEG on white and near-white on that colour', async () => {
  const wrong: string[] = [];
  const low: string[] = [];
  for (const factor of [3, 4]) {
    for (const name of kenneyNames) {
      const meta = await sharp(kenneyPath(name)).metadata();
      const [w, h] = [meta.width! * factor, meta.height! * factor];
      const reference = alphaReference({ width: w, height: h, data: new Uint8Array(await sharp(kenneyPath(name)).resize(w, h).ensureAlpha().raw().toBuffer()) });
      for (const colour of ['#ffffff', '#f4f4f4']) {
        const jpeg = await sharp(kenneyPath(name)).resize(w, h).flatten({ background: colour }).jpeg({ quality: 80 }).toBuffer();
        const { data, info } = await sharp(jpeg).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
        const { mask, method } = computeMask({ width: info.width, height: info.height, data: new Uint8Array(data) });
        if (method !== 'background') wrong.push(`${name} ×${factor} on ${colour}: ${method}`);
        const score = iou(mask.data, reference);
        if (score < 0.9) low.push(`${name} ×${factor} on ${colour} ${score.toFixed(2)}`);
      }
    }
  }
  console.log(`sprites enlarged as JPEG on white, near-white: ${wrong.length} read as something else (${wrong.join(', ')}); IoU under 0.9: ${low.join(', ')}`);
  expect(wrong).toEqual([]);
  // flyMan's wings and spikeMan's spikes are nearly the background's colour.
  expect(low.every((l) => /^(flyMan_stand|spikeMan_walk1) /.test(l)), low.join(', ')).toBe(true);
});

describe('computeMask on the kenney sprites (alpha)', () => {
  it.each(kenneyNames)('%s gives one piece matching alpha > 127', async (name) => {
    const picture = await loadPicture(kenneyPath(name));
    const { mask, method } = computeMask(picture);
    const ref = alphaReference(picture);
    expect(method).toBe('alpha');
    expect(pieceCount(mask.data, mask.width, mask.height)).toBe(1);
    expect(iou(mask.data, ref)).toBeGreaterThanOrEqual(0.99);
    const withHole = ['adventurer_jump', 'player_walk1', 'soldier_walk1'];
    expect(holeCount(mask.data, mask.width, mask.height)).toBe(withHole.includes(name) ? 1 : 0);
  });

  it.each(kenneyNames)('%s composited over a flat colour gives nearly the same mask (background)', async (name) => {
    const sprite = await loadPicture(kenneyPath(name));
    const bg = [40, 200, 60]; // a green none of the sprites is made of
    const over = flatPicture(sprite.width, sprite.height, [...bg, 255]);
    for (let i = 0; i < sprite.width * sprite.height; i++) {
      const a = sprite.data[4 * i + 3] / 255;
      for (let c = 0; c < 3; c++) (over.data as Uint8Array)[4 * i + c] = Math.round(sprite.data[4 * i + c] * a + bg[c] * (1 - a));
    }
    const { mask, method } = computeMask(over);
    expect(method).toBe('background');
    expect(pieceCount(mask.data, mask.width, mask.height)).toBe(1);
    expect(iou(mask.data, alphaReference(sprite))).toBeGreaterThanOrEqual(0.93);
  });
});

// Bug: a sprite saved on a digital gradient (a sky) has a border that varies, which chose the ink method (made for
// photographed paper): IoU 0.85–0.96 on the sprites, 0.32 on mouse_walk. The border follows a linear ramp exactly,
// and what differs from the ramp is the sprite (`fitBorderGradient`).
describe('computeMask on the kenney sprites laid on a sky gradient (background ramp)', () => {
  /** The sprite composited over a vertical ramp from `top` to `bottom`, 10 px of margin all round. */
  const onSky = (sprite: Picture, top: readonly number[], bottom: readonly number[]): Picture => {
    const [width, height] = [sprite.width + 20, sprite.height + 20];
    const out = flatPicture(width, height, [0, 0, 0, 255]);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const t = y / (height - 1);
        const [sx, sy] = [x - 10, y - 10];
        const inside = sx >= 0 && sy >= 0 && sx < sprite.width && sy < sprite.height;
        const a = inside ? sprite.data[4 * (sy * sprite.width + sx) + 3] / 255 : 0;
        for (let c = 0; c < 3; c++) {
          const sky = top[c] + t * (bottom[c] - top[c]);
          (out.data as Uint8Array)[4 * (y * width + x) + c] = Math.round(a * (inside ? sprite.data[4 * (sy * sprite.width + sx) + c] : 0) + (1 - a) * sky);
        }
      }
    }
    return out;
  };

  it.each(kenneyNames)('%s on a sky gives nearly its alpha mask (background)', async (name) => {
    const sprite = await loadPicture(kenneyPath(name));
    const picture = onSky(sprite, [150, 200, 255], [230, 240, 255]);
    const { mask, method } = computeMask(picture);
    expect(method).toBe('background');
    const ref = new Uint8Array(picture.width * picture.height);
    const alpha = alphaReference(sprite);
    for (let y = 0; y < sprite.height; y++) ref.set(alpha.subarray(y * sprite.width, (y + 1) * sprite.width), (y + 10) * picture.width + 10);
    expect(iou(mask.data, ref)).toBeGreaterThanOrEqual(0.95);
  });
});

describe('computeMask on generated pictures', () => {
  const w = 256, h = 256;
  const shape = figureShape(w, h);

  it('black shape on white, with specks: exactly the shape (background)', () => {
    const p = flatPicture(w, h, [255, 255, 255, 255]);
    paint(p, shape, [0, 0, 0, 255]);
    addSpecks(p, shape, 40, [0, 0, 0, 255], 1);
    const { mask, method } = computeMask(p);
    expect(method).toBe('background');
    expect([...mask.data]).toEqual([...shape]);
  });

  it('coloured shape on a flat colour, with specks: exactly the shape (background)', () => {
    const p = flatPicture(w, h, [30, 120, 160, 255]);
    paint(p, shape, [230, 140, 40, 255]);
    addSpecks(p, shape, 40, [200, 60, 60, 255], 2);
    const { mask, method } = computeMask(p);
    expect(method).toBe('background');
    expect([...mask.data]).toEqual([...shape]);
  });

  it('alpha shape with opaque specks: exactly the shape (alpha)', () => {
    const p = flatPicture(w, h, [0, 0, 0, 0]);
    paint(p, shape, [90, 90, 200, 255]);
    addSpecks(p, shape, 40, [90, 90, 200, 255], 3);
    const { mask, method } = computeMask(p);
    expect(method).toBe('alpha');
    expect([...mask.data]).toEqual([...shape]);
  });

  it('keeps a real hole of a silhouette (background and alpha)', () => {
    const ring = shapeMask(w, h, (x, y) => ((x - 128) ** 2 + (y - 128) ** 2 < 80 ** 2) && ((x - 128) ** 2 + (y - 128) ** 2 >= 20 ** 2));
    const p = flatPicture(w, h, [255, 255, 255, 255]);
    paint(p, ring, [20, 20, 20, 255]);
    const r = computeMask(p);
    expect(r.method).toBe('background');
    expect([...r.mask.data]).toEqual([...ring]);
    const q = flatPicture(w, h, [0, 0, 0, 0]);
    paint(q, ring, [20, 20, 20, 255]);
    expect([...computeMask(q).mask.data]).toEqual([...ring]);
  });

  it('an outline drawing on flat white is recognised as ink and filled', () => {
    // The figure's outline, 3 px wide: the figure minus its erosion.
    const outline = shapeMask(w, h, (x, y) => {
      if (!shape[y * w + x]) return false;
      for (let dy = -3; dy <= 3; dy++) for (let dx = -3; dx <= 3; dx++) {
        const xx = x + dx, yy = y + dy;
        if (dx * dx + dy * dy <= 9 && (xx < 0 || yy < 0 || xx >= w || yy >= h || !shape[yy * w + xx])) return true;
      }
      return false;
    });
    const p = flatPicture(w, h, [250, 250, 250, 255]);
    paint(p, outline, [30, 30, 30, 255]);
    const { mask, method } = computeMask(p);
    expect(method).toBe('ink');
    expect(pieceCount(mask.data, w, h)).toBe(1);
    expect(holeCount(mask.data, w, h)).toBe(0);
    // The ink method grows the filled drawing by its size / 275 (here under a pixel; hand-made masks
    // hold the whole stroke and more), which the pixel grid rounds up to about one pixel.
    expect(boxSize(shape, w, h) / 275).toBeLessThan(1);
    expect(iou(mask.data, morphology(shape, w, h, 'dilate', 1))).toBeGreaterThanOrEqual(0.97);
    // Forcing 'background' keeps only the lines.
    expect(iou(computeMask(p, { method: 'background' }).mask.data, outline)).toBe(1);
  });

  it('line art on a transparent background has its inside filled (alpha)', () => {
    const ring = shapeMask(w, h, (x, y) => {
      const r = Math.hypot(x - 128, y - 128);
      return r < 70 && r >= 67;
    });
    const p = flatPicture(w, h, [0, 0, 0, 0]);
    paint(p, ring, [10, 10, 10, 255]);
    const auto = computeMask(p);
    expect(auto.method).toBe('alpha');
    expect([...auto.mask.data]).toEqual([...fillHoles(ring, w, h)]);
    // Asking for 'alpha' explicitly takes the alpha as it is.
    expect([...computeMask(p, { method: 'alpha' }).mask.data]).toEqual([...ring]);
  });

  it('a drawing with a gap in its outline, on unevenly lit paper, is closed and filled (ink)', () => {
    const disc = shapeMask(w, h, (x, y) => (x - 128) ** 2 + (y - 128) ** 2 < 70 ** 2);
    const circle = shapeMask(w, h, (x, y) => {
      const r = Math.hypot(x - 128, y - 128);
      return r < 70 && r >= 66 && !(x > 125 && x < 129 && y < 128); // a 3 px gap at the top
    });
    const rand = random(7);
    const p = flatPicture(w, h, [0, 0, 0, 255]);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      const paper = 150 + 60 * (x / w) + 20 * (y / h) + Math.round(rand() * 4 - 2);
      const v = circle[y * w + x] ? paper - 70 : paper;
      (p.data as Uint8Array).set([v, v, v - 10, 255], 4 * (y * w + x));
    }
    const { mask, method } = computeMask(p);
    expect(method).toBe('ink');
    expect(pieceCount(mask.data, w, h)).toBe(1);
    expect(iou(mask.data, morphology(disc, w, h, 'dilate', boxSize(disc, w, h) / 275))).toBeGreaterThanOrEqual(0.97);
  });
});

describe('computeMask errors', () => {
  it('NO_FOREGROUND: every pixel transparent', () => {
    const msg = expectHoneError(() => computeMask(flatPicture(40, 30, [255, 0, 0, 0])), 'NO_FOREGROUND');
    expect(msg).toMatch(/transparent/);
  });

  it('NO_FOREGROUND: only a speck stands out', () => {
    const p = flatPicture(40, 30, [255, 255, 255, 255]);
    (p.data as Uint8Array).set([0, 0, 0, 255], 4 * (15 * 40 + 20));
    expectHoneError(() => computeMask(p), 'NO_FOREGROUND');
  });

  it('NO_FOREGROUND: a photo of blank paper', () => {
    const rand = random(3);
    const p = flatPicture(120, 90, [0, 0, 0, 255]);
    for (let i = 0; i < 120 * 90; i++) {
      const v = 140 + Math.round((60 * (i % 120)) / 120 + rand() * 4);
      (p.data as Uint8Array).set([v, v, v, 255], 4 * i);
    }
    expectHoneError(() => computeMask(p), 'NO_FOREGROUND');
  });

  it('NO_FOREGROUND: a fully opaque single-colour picture (a blank page)', () => {
    expectHoneError(() => computeMask(flatPicture(40, 30, [120, 50, 200, 255])), 'NO_FOREGROUND');
    expectHoneError(() => computeMask(flatPicture(40, 30, [120, 50, 200, 255]), { method: 'background' }), 'NO_FOREGROUND');
  });

  it('ALL_FOREGROUND: a half-transparent picture with no clear pixel', () => {
    expectHoneError(() => computeMask(flatPicture(40, 30, [120, 50, 200, 200])), 'ALL_FOREGROUND');
  });

  it('ALL_FOREGROUND: the alpha method on a picture with no transparency', () => {
    const p = flatPicture(40, 30, [255, 255, 255, 255]);
    paint(p, shapeMask(40, 30, (x, y) => x > 10 && x < 30 && y > 5 && y < 25), [0, 0, 0, 255]);
    const msg = expectHoneError(() => computeMask(p, { method: 'alpha' }), 'ALL_FOREGROUND');
    expect(msg).toMatch(/alpha/);
  });

  it('ALL_FOREGROUND: a frame drawn all around the picture, filled by the ink method', () => {
    const p = flatPicture(60, 60, [255, 255, 255, 255]);
    paint(p, shapeMask(60, 60, (x, y) => x < 3 || y < 3 || x >= 57 || y >= 57), [0, 0, 0, 255]);
    expectHoneError(() => computeMask(p, { method: 'ink' }), 'ALL_FOREGROUND');
  });

  it('BAD_ARGUMENT: data of the wrong size, a bad option', () => {
    expectHoneError(() => computeMask({ width: 10, height: 10, data: new Uint8Array(10) }), 'BAD_ARGUMENT');
    const p = flatPicture(10, 10, [0, 0, 0, 0]);
    expect(expectHoneError(() => computeMask(p, { tolerance: Number.NaN }), 'BAD_ARGUMENT')).toMatch(/tolerance/);
    expect(expectHoneError(() => computeMask(p, { grow: -1 }), 'BAD_ARGUMENT')).toMatch(/grow/);
    expectHoneError(() => computeMask(p, { method: 'magic' as never }), 'BAD_ARGUMENT');
  });
});

describe('computeMask property: a shape drawn on a plain background is found exactly', () => {
  const colour = fc.tuple(fc.integer({ min: 0, max: 255 }), fc.integer({ min: 0, max: 255 }), fc.integer({ min: 0, max: 255 }));
  const scene = fc
    .record({
      w: fc.integer({ min: 16, max: 120 }),
      h: fc.integer({ min: 16, max: 120 }),
      ellipse: fc.boolean(),
      // Centre and half-sizes as fractions: the shape may touch or cross the border but covers
      // less than half of it, so the border's colour stays the background's.
      cx: fc.double({ min: 0.1, max: 0.9, noNaN: true }),
      cy: fc.double({ min: 0.1, max: 0.9, noNaN: true }),
      rx: fc.double({ min: 0.08, max: 0.35, noNaN: true }),
      ry: fc.double({ min: 0.08, max: 0.35, noNaN: true }),
      bg: colour,
      fg: colour,
      alpha: fc.boolean(),
    })
    .filter((s) => Math.abs(s.bg[0] - s.fg[0]) + Math.abs(s.bg[1] - s.fg[1]) + Math.abs(s.bg[2] - s.fg[2]) > 60);

  it('rectangles and ellipses, opaque or alpha', () => {
    fc.assert(
      fc.property(scene, (s) => {
        const { w, h } = s;
        const cx = s.cx * w, cy = s.cy * h, rx = Math.max(2.5, s.rx * w), ry = Math.max(2.5, s.ry * h);
        const shape = shapeMask(w, h, (x, y) => (s.ellipse ? ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2 <= 1 : Math.abs(x - cx) <= rx && Math.abs(y - cy) <= ry));
        const area = shape.reduce((a, b) => a + b, 0);
        fc.pre(area >= 16 && pieceCount(shape, w, h) === 1);
        const p = flatPicture(w, h, [...s.bg, s.alpha ? 0 : 255]);
        paint(p, shape, [...s.fg, 255]);
        const { mask, method } = computeMask(p);
        expect(method).toBe(s.alpha ? 'alpha' : 'background');
        expect([...mask.data]).toEqual([...shape]);
      }),
      { numRuns: 300 },
    );
  });
});
