import type { Picture } from '../types.ts';
import { pushRun, type RunList } from './pushRun.ts';

/** What `colourRuns` found. */
export interface ColourRuns extends RunList {
  /** How many pixels were transparent (alpha ≤ 127); they count as background. */
  readonly transparent: number;
}

const littleEndian = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/**
 * The runs of pixels whose colour differs from the background colour `(r, g, b)` by more than
 * `tolerance`, measured as |ΔR| + |ΔG| + |ΔB| (0 … 765), in one read-only pass. Transparent pixels
 * (alpha ≤ 127) are background and are counted, so a caller learns for free whether alpha is real.
 *
 * A pixel exactly of the background colour, or repeating the colour that opened its run (a flat
 * fill), costs one comparison of its 32-bit word.
 * @example colourRuns(photo, 255, 255, 255, 48).runCount
 */
export function colourRuns(picture: Picture, r: number, g: number, b: number, tolerance: number): ColourRuns {
  const { width, height, data } = picture;
  if (!littleEndian || data.byteOffset % 4 !== 0) return bytewise(picture, r, g, b, tolerance);
  // Signed words keep V8 on small integers (a Uint32 above 2³¹ would become a double); the sign
  // bit is the top bit of alpha, so a word >= 0 is a transparent pixel.
  const words = new Int32Array(data.buffer, data.byteOffset, width * height);
  const background = (255 << 24) | (b << 16) | (g << 8) | r;
  let runs = new Int32Array(4 * 256);
  let runCount = 0;
  let transparent = 0;
  for (let y = 0; y < height; y++) {
    const row = y * width;
    let x = 0;
    while (x < width) {
      // Tight loops over the two common cases: the background colour, and a flat fill.
      while (x < width && words[row + x] === background) x++;
      if (x === width) break;
      const first = words[row + x];
      if (first >= 0) {
        transparent++;
        x++;
        continue;
      }
      if (distance(first, r, g, b) <= tolerance) {
        x++;
        continue;
      }
      const start = x++;
      while (x < width) {
        const v = words[row + x];
        if (v === first) {
          x++;
          continue;
        }
        if (v === background || v >= 0 || distance(v, r, g, b) <= tolerance) break;
        x++;
      }
      runs = pushRun(runs, runCount++, y, start, x);
    }
  }
  return { runs, runCount, transparent };
}

/** |ΔR| + |ΔG| + |ΔB| between the little-endian RGBA word `v` and `(r, g, b)`. */
function distance(v: number, r: number, g: number, b: number): number {
  const d0 = (v & 255) - r;
  const d1 = ((v >> 8) & 255) - g;
  const d2 = ((v >> 16) & 255) - b;
  return (d0 < 0 ? -d0 : d0) + (d1 < 0 ? -d1 : d1) + (d2 < 0 ? -d2 : d2);
}

/** The same test byte by byte, for big-endian machines or unaligned views. */
function bytewise(picture: Picture, r: number, g: number, b: number, tolerance: number): ColourRuns {
  const { width, height, data } = picture;
  let runs = new Int32Array(4 * 256);
  let runCount = 0;
  let transparent = 0;
  for (let y = 0; y < height; y++) {
    let start = -1;
    for (let x = 0; x < width; x++) {
      const j = 4 * (y * width + x);
      const opaque = data[j + 3] >= 128;
      if (!opaque) transparent++;
      const fg = opaque && Math.abs(data[j] - r) + Math.abs(data[j + 1] - g) + Math.abs(data[j + 2] - b) > tolerance;
      if (fg === start >= 0) continue;
      if (fg) start = x;
      else {
        runs = pushRun(runs, runCount++, y, start, x);
        start = -1;
      }
    }
    if (start >= 0) runs = pushRun(runs, runCount++, y, start, width);
  }
  return { runs, runCount, transparent };
}
