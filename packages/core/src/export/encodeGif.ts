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
const { GIFEncoder, applyPalette, quantize } = gifenc;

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
  const gif = GIFEncoder();
  const delay = 1000 / options.fps;
  frames.forEach((frame, i) => {
    const palette = shared ?? buildPalette([frame], colours);
    const full: Palette = transparent ? [...palette, [0, 0, 0]] : palette;
    const index = applyPalette(frame.data, palette, 'rgb565');
    if (transparent) {
      const cut = palette.length;
      for (let p = 0; p < index.length; p++) if (frame.data[4 * p + 3] < ALPHA_CUT) index[p] = cut;
    }
    gif.writeFrame(index, width, height, {
      palette: full,
      delay,
      repeat: options.loop === false ? -1 : 0,
      ...(transparent ? { transparent: true, transparentIndex: palette.length } : {}),
    });
  });
  gif.finish();
  return gif.bytes();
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
  for (let i = 3; i < frame.data.length; i += 4) if (frame.data[i] < ALPHA_CUT) return true;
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
