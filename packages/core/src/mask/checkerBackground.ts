import type { Picture } from '../types.ts';
import { borderPixels } from './estimateBorderColour.ts';
import { labelComponents } from './labelComponents.ts';

/** Least share of the border the two colours must cover together (a tight sprite touches its border), and each alone. */
const BOTH = 0.6;
const EACH = 0.2;
/** Least share of the border's pixels at which the colour switches straight from one checker colour to the other. */
const SWITCHES = 0.03;
/** …and least count of such switches, 2 of them on each of 3 sides at least (a pattern all round, not a piece touching). */
const MIN_SWITCHES = 8;
/** Least |ΔR| + |ΔG| + |ΔB| between the two colours: paper's grain spans neighbouring levels, a checkerboard does not. */
const APART = 60;

/**
 * The foreground of a picture whose background is a two-colour checkerboard (a "transparent" sprite saved with the
 * editor's checkerboard baked in, a common download), or null when the border is not made of two colours.
 *
 * The border's colours are counted in bins of 16 levels per channel; when the two commonest cover 60 % of it, each
 * at least a fifth, their mean colours lie at least 60 apart (|ΔR| + |ΔG| + |ΔB|) and the colour switches straight
 * from one to the other at 3 % of the border's pixels or more, at least 8 times and twice on each of 3 sides (a
 * pattern all round, not a character touching a flat background), the background is every
 * pixel joined to the border (4-connected) within `tolerance` of either colour. Only what is joined to the border
 * is background, so the sprite's own white or grey parts (eyes, highlights) stay foreground.
 * @param picture RGBA, image pixels.
 * @param tolerance |ΔR| + |ΔG| + |ΔB| within which a pixel matches a checker colour.
 * @returns A `width * height` 0/1 mask, row-major (possibly several pieces), or null.
 * @example checkerBackground(sprite, 48) // null for a white or transparent background
 */
export function checkerBackground(picture: Picture, tolerance: number): Uint8Array | null {
  const { width, height, data } = picture;
  const counts = new Uint32Array(4096);
  const sums = new Float64Array(3 * 4096);
  let total = 0;
  const ring = borderPixels(width, height);
  for (let k = 0; k < ring.length; k++) {
    const j = 4 * ring[k];
    const bin = ((data[j] >> 4) << 8) | ((data[j + 1] >> 4) << 4) | (data[j + 2] >> 4);
    counts[bin]++;
    sums[3 * bin] += data[j];
    sums[3 * bin + 1] += data[j + 1];
    sums[3 * bin + 2] += data[j + 2];
    total++;
  }
  let first = 0;
  let second = -1;
  for (let bin = 1; bin < 4096; bin++) {
    if (counts[bin] > counts[first]) [second, first] = [first, bin];
    else if (second < 0 || counts[bin] > counts[second]) second = bin;
  }
  if (second < 0 || counts[first] + counts[second] < BOTH * total || counts[second] < EACH * total) return null;
  const colour = (bin: number) => [0, 1, 2].map((c) => sums[3 * bin + c] / counts[bin]);
  const [a, b] = [colour(first), colour(second)];
  if (Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]) < APART) return null;
  // A checkerboard switches between its colours every few pixels all along the border; a character that merely
  // touches a flat background does not.
  const binOf = (i: number) => ((data[4 * i] >> 4) << 8) | ((data[4 * i + 1] >> 4) << 4) | (data[4 * i + 2] >> 4);
  let switches = 0;
  let patternedSides = 0;
  const runAlong = (start: number, step: number, count: number) => {
    let side = 0;
    for (let k = 1; k < count; k++) {
      const [p, q] = [binOf(start + (k - 1) * step), binOf(start + k * step)];
      if ((p === first && q === second) || (p === second && q === first)) side++;
    }
    switches += side;
    if (side >= 2) patternedSides++;
  };
  runAlong(0, 1, width);
  runAlong((height - 1) * width, 1, width);
  runAlong(0, width, height);
  runAlong(width - 1, width, height);
  if (switches < Math.max(MIN_SWITCHES, SWITCHES * total) || patternedSides < 3) return null;
  const near = new Uint8Array(width * height);
  for (let i = 0, j = 0; i < near.length; i++, j += 4) {
    const da = Math.abs(data[j] - a[0]) + Math.abs(data[j + 1] - a[1]) + Math.abs(data[j + 2] - a[2]);
    const db = Math.abs(data[j] - b[0]) + Math.abs(data[j + 1] - b[1]) + Math.abs(data[j + 2] - b[2]);
    near[i] = data[j + 3] >= 128 && Math.min(da, db) <= tolerance ? 1 : 0;
  }
  const pieces = labelComponents(near, width, height, 1, 4);
  const foreground = new Uint8Array(width * height).fill(1);
  for (let k = 0; k < pieces.runCount; k++) {
    const r = pieces.runs;
    const row = r[4 * k] * width;
    if (pieces.touchesBorder[r[4 * k + 3]]) foreground.fill(0, row + r[4 * k + 1], row + r[4 * k + 2]);
  }
  return foreground;
}
