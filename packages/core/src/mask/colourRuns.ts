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
 * fill), costs one comparison of its 32-bit word, or an eighth of one where eight such words follow.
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
    const end = row + width;
    let i = row;
    while (i < end) {
      // Tight loops over the two common cases: the background colour, and a flat fill; eight words
      // at a time first (one test of their XOR with the colour), the last few one by one.
      while (i + 8 <= end && sameWord8(words, i, background)) i += 8;
      while (i < end && words[i] === background) i++;
      if (i === end) break;
      const first = words[i];
      if (first >= 0) {
        transparent++;
        i++;
        continue;
      }
      if (distance(first, r, g, b) <= tolerance) {
        i++;
        continue;
      }
      const start = i++;
      while (i + 8 <= end && sameWord8(words, i, first)) i += 8;
      while (i < end) {
        const v = words[i];
        if (v === first) {
          i++;
          continue;
        }
        if (v === background || v >= 0 || distance(v, r, g, b) <= tolerance) break;
        i++;
      }
      runs = pushRun(runs, runCount++, y, start - row, i - row);
    }
  }
  return { runs, runCount, transparent };
}

/** True when the eight words from `i` on all equal `v`. */
function sameWord8(words: Int32Array, i: number, v: number): boolean {
  return ((words[i] ^ v) | (words[i + 1] ^ v) | (words[i + 2] ^ v) | (words[i + 3] ^ v) | (words[i + 4] ^ v) | (words[i + 5] ^ v) | (words[i + 6] ^ v) | (words[i + 7] ^ v)) === 0;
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
