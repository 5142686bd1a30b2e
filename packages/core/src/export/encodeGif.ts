import * as gifencModule from 'gifenc';
import type { Palette } from 'gifenc';
import type { Picture } from '../types.ts';
import { HoneError } from '../errors.ts';

/** Options of {@link encodeGif}. */
export interface GifOptions {
  /** Frames per second (> 0). GIF delays are whole hundredths of a second, so 24 fps plays at 25. */
  readonly fps: number;
  /** Loop forever (default true) or play once. */
  readonly loop?: boolean;
  /**
   * `global` (default): one palette from a sample of the frames, shared by all (fast, no flicker between
   * frames); `frame`: a palette per frame (better colours when frames differ a lot, slower).
   */
  readonly palette?: 'global' | 'frame';
}

// gifenc ships CommonJS for node (named exports not detectable: they sit on `default`) and ESM for bundlers.
const gifenc: typeof gifencModule = 'GIFEncoder' in gifencModule ? gifencModule : (gifencModule as unknown as { default: typeof gifencModule }).default;
const { GIFEncoder, quantize } = gifenc;

/** Pixels with alpha below this are the GIF's transparent colour; the rest are opaque. */
const ALPHA_CUT = 128;
/** At most this many frames are sampled to build a global palette. */
const PALETTE_SAMPLES = 6;

/**
 * Encodes frames as an animated GIF (gifenc): 255 quantised colours plus one transparent index when any
 * pixel is transparent (GIF transparency is 1 bit: alpha < 128 is cut, so render over a background colour
 * for smooth edges).
 * @param frames Straight RGBA pictures, all the same size.
 * @param options Frame rate, looping, palette mode.
 * @returns GIF bytes.
 * @throws HoneError `BAD_ARGUMENT` for no frames, frames of different sizes or fps ≤ 0.
 * @example const gif = encodeGif(frames, { fps: 24 })
 */
export function encodeGif(frames: readonly Picture[], options: GifOptions): Uint8Array {
  const { width, height } = checkFrames(frames);
  if (!(options.fps > 0)) throw new HoneError('BAD_ARGUMENT', `fps ${options.fps} is not positive`);
  const transparent = frames.some(hasTransparency);
  const colours = transparent ? 255 : 256;
  const shared = options.palette === 'frame' ? null : buildPalette(sampleFrames(frames), colours);
  // One colour lookup per palette, filled as colours are met: with the shared palette every frame reuses it.
  let lookup = shared ? paletteLookup(shared) : null;
  const gif = GIFEncoder();
  const delay = 1000 / options.fps;
  frames.forEach((frame, i) => {
    const palette = shared ?? buildPalette([frame], colours);
    if (!shared) lookup = paletteLookup(palette);
    const full: Palette = transparent ? [...palette, [0, 0, 0]] : palette;
    const index = indexPixels(frame.data, lookup!, transparent ? palette.length : -1);
    gif.writeFrame(index, width, height, {
      // The shared palette is the GIF's global colour table (written with the first frame), not repeated per frame.
      palette: shared && i > 0 ? undefined : full,
      delay,
      repeat: options.loop === false ? -1 : 0,
      ...(transparent ? { transparent: true, transparentIndex: palette.length } : {}),
    });
  });
  gif.finish();
  return gif.bytes();
}

/** A palette and its colour cache: RGB 5-5-5 bin → palette index (−1: not met yet). */
interface PaletteLookup {
  readonly palette: Palette;
  readonly bins: Int16Array;
}

function paletteLookup(palette: Palette): PaletteLookup {
  return { palette, bins: new Int16Array(32768).fill(-1) };
}

/**
 * Palette indices of straight RGBA pixels: each RGB 5-5-5 bin takes the palette colour nearest the first pixel
 * met in it (as gifenc's `applyPalette` does), cached across frames; alpha < `ALPHA_CUT` gets `cut` (when ≥ 0).
 */
function indexPixels(data: Uint8Array | Uint8ClampedArray, lookup: PaletteLookup, cut: number): Uint8Array {
  const count = data.length >> 2;
  const index = new Uint8Array(count);
  // Little-endian RGBA words (R in the low byte), as the renderer writes them; an unaligned view is copied first.
  const bytes = data.byteOffset % 4 === 0 ? data : new Uint8Array(data);
  const words = new Uint32Array(bytes.buffer, bytes.byteOffset, count);
  const { bins, palette } = lookup;
  for (let p = 0; p < count; p++) {
    const w = words[p];
    if (cut >= 0 && w >>> 24 < ALPHA_CUT) {
      index[p] = cut;
      continue;
    }
    const r = w & 255, g = (w >>> 8) & 255, b = (w >>> 16) & 255;
    // 5 bits per channel, the bins of gifenc's 'rgb565' mode, so the indices are the ones it would give.
    const bin = ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
    let k = bins[bin];
    if (k < 0) bins[bin] = k = nearestColour(palette, r, g, b);
    index[p] = k;
  }
  return index;
}

function nearestColour(palette: Palette, r: number, g: number, b: number): number {
  let best = 0;
  let bestDistance = Infinity;
  for (let k = 0; k < palette.length; k++) {
    const c = palette[k];
    const d = (c[0] - r) ** 2 + (c[1] - g) ** 2 + (c[2] - b) ** 2;
    if (d <= bestDistance) {
      // On a tie the later colour wins, as in gifenc.
      bestDistance = d;
      best = k;
    }
  }
  return best;
}

function checkFrames(frames: readonly Picture[]): { width: number; height: number } {
  if (frames.length === 0) throw new HoneError('BAD_ARGUMENT', 'no frames to encode');
  const { width, height } = frames[0];
  for (const f of frames) {
    if (f.width !== width || f.height !== height || f.data.length !== width * height * 4) {
      throw new HoneError('BAD_ARGUMENT', `frames differ in size (${f.width}×${f.height} and ${width}×${height})`);
    }
  }
  return { width, height };
}

function hasTransparency(frame: Picture): boolean {
  const { data } = frame;
  if (data.byteOffset % 4 !== 0) {
    for (let i = 3; i < data.length; i += 4) if (data[i] < ALPHA_CUT) return true;
    return false;
  }
  // Little-endian RGBA words: alpha is the top byte, so alpha < 128 is a word below 2³¹.
  const words = new Uint32Array(data.buffer, data.byteOffset, data.length >> 2);
  for (let i = 0; i < words.length; i++) if (words[i] < 0x80000000) return true;
  return false;
}

function sampleFrames(frames: readonly Picture[]): Picture[] {
  const step = Math.max(1, Math.floor(frames.length / PALETTE_SAMPLES));
  return frames.filter((_, i) => i % step === 0).slice(0, PALETTE_SAMPLES);
}

/** A palette from the opaque pixels of some frames (a transparent pixel must not take a colour slot). */
function buildPalette(frames: readonly Picture[], colours: number): Palette {
  let count = 0;
  for (const f of frames) for (let i = 3; i < f.data.length; i += 4) if (f.data[i] >= ALPHA_CUT) count++;
  if (count === 0) return [[0, 0, 0]];
  // A quarter of a million pixels is plenty for the quantiser: take every n-th of a bigger sample.
  const stride = Math.max(1, Math.ceil(count / 250_000));
  const pixels = new Uint8Array(4 * Math.ceil(count / stride));
  let o = 0;
  let seen = 0;
  for (const f of frames) {
    for (let i = 0; i < f.data.length; i += 4) {
      if (f.data[i + 3] < ALPHA_CUT || seen++ % stride !== 0) continue;
      pixels[o] = f.data[i];
      pixels[o + 1] = f.data[i + 1];
      pixels[o + 2] = f.data[i + 2];
      pixels[o + 3] = 255;
      o += 4;
    }
  }
  return quantize(pixels.subarray(0, o), colours, { format: 'rgb565' });
}
