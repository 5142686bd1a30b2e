import type { Picture } from '../types.ts';
import { borderPixels } from './estimateBorderColour.ts';

/** A background colour that changes linearly across the picture (a digital gradient), fitted to its border. */
export interface BorderGradient {
  /**
   * Per channel R, G, B: `[a, bx, by]`, 9 numbers, the colour at pixel (x, y) being a + bx·x + by·y (image pixels,
   * origin top-left, y down; levels 0 … 255).
   */
  readonly coefficients: Float64Array;
  /**
   * Of the border pixels near the fitted colour (|ΔR| + |ΔG| + |ΔB| ≤ 24), the share within 2 of it, 0 … 1: most
   * of a digital gradient, little of photographed paper (its grain is everywhere).
   */
  readonly flat: number;
}

/** Border pixels farther than this from a fit (|ΔR| + |ΔG| + |ΔB|) are a character touching the border. */
const NEAR = 24;
/** Least-squares fits, each through the pixels near the one before. */
const FITS = 4;

/**
 * Fits a linear colour ramp to the picture's border, robustly: a least-squares plane per channel through the
 * border's opaque pixels, then again (3 times) through those within 24 of the last plane (a character touching the
 * border leaves it). Why: a sprite saved on a gradient (a sky) has no single background colour, and the ink method,
 * which a varying border otherwise selects, is made for photographed paper; a ramp that the border follows to
 * within 2 levels is a digital background, and what differs from it is the character. Written by hand: a 3 × 3
 * solve.
 * @param picture RGBA, image pixels.
 * @returns The ramp, or null when the border has too few opaque pixels or its positions are degenerate.
 * @example const ramp = fitBorderGradient(sprite); if (ramp && ramp.flat >= 0.8) ...
 */
export function fitBorderGradient(picture: Picture): BorderGradient | null {
  const { width, height, data } = picture;
  const ring = borderPixels(width, height);
  const keep = new Uint8Array(ring.length);
  for (let k = 0; k < ring.length; k++) keep[k] = data[4 * ring[k] + 3] >= 128 ? 1 : 0;
  const opaque = Uint8Array.from(keep);
  let coefficients = fitPlanes(picture, ring, keep);
  // Refits through the pixels near the last fit: a dark character on the border pulls the first plane off, and
  // the first cut keeps some of it; later fits let go of it (the test with a block over a third of an edge).
  for (let round = 0; round < FITS - 1 && coefficients; round++) {
    for (let k = 0; k < ring.length; k++) keep[k] = opaque[k] && distance(data, ring[k], width, coefficients) <= NEAR ? 1 : 0;
    coefficients = fitPlanes(picture, ring, keep);
  }
  if (!coefficients) return null;
  let near = 0;
  let flat = 0;
  for (let k = 0; k < ring.length; k++) {
    if (data[4 * ring[k] + 3] < 128) continue;
    const d = distance(data, ring[k], width, coefficients);
    if (d <= NEAR) near++;
    if (d <= 2) flat++;
  }
  return { coefficients, flat: near > 0 ? flat / near : 0 };
}

/** |ΔR| + |ΔG| + |ΔB| between pixel i and the ramp at its position. */
function distance(data: ArrayLike<number>, i: number, width: number, c: Float64Array): number {
  const x = i % width;
  const y = (i - x) / width;
  let sum = 0;
  for (let ch = 0; ch < 3; ch++) sum += Math.abs(data[4 * i + ch] - (c[3 * ch] + c[3 * ch + 1] * x + c[3 * ch + 2] * y));
  return sum;
}

/** Least-squares planes a + bx·x + by·y per channel through the kept ring pixels; null when singular or too few. */
function fitPlanes(picture: Picture, ring: Int32Array, keep: Uint8Array): Float64Array | null {
  const { width, data } = picture;
  // Normal equations in coordinates centred on the picture (better conditioned): M · [a, bx, by] = v per channel.
  const [cx, cy] = [(width - 1) / 2, (picture.height - 1) / 2];
  let n = 0;
  let sx = 0;
  let sy = 0;
  let sxx = 0;
  let sxy = 0;
  let syy = 0;
  const v = new Float64Array(9);
  for (let k = 0; k < ring.length; k++) {
    if (!keep[k]) continue;
    const i = ring[k];
    const x = (i % width) - cx;
    const y = Math.floor(i / width) - cy;
    n++;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
    for (let ch = 0; ch < 3; ch++) {
      const level = data[4 * i + ch];
      v[3 * ch] += level;
      v[3 * ch + 1] += level * x;
      v[3 * ch + 2] += level * y;
    }
  }
  if (n < 8) return null;
  const m = [n, sx, sy, sx, sxx, sxy, sy, sxy, syy];
  const det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (!(Math.abs(det) > 1e-9 * n * n * n)) return null;
  const out = new Float64Array(9);
  for (let ch = 0; ch < 3; ch++) {
    const [b0, b1, b2] = [v[3 * ch], v[3 * ch + 1], v[3 * ch + 2]];
    // Cramer's rule.
    const a = (b0 * (m[4] * m[8] - m[5] * m[7]) - m[1] * (b1 * m[8] - m[5] * b2) + m[2] * (b1 * m[7] - m[4] * b2)) / det;
    const bx = (m[0] * (b1 * m[8] - m[5] * b2) - b0 * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * b2 - b1 * m[6])) / det;
    const by = (m[0] * (m[4] * b2 - b1 * m[7]) - m[1] * (m[3] * b2 - b1 * m[6]) + b0 * (m[3] * m[7] - m[4] * m[6])) / det;
    // Back to coordinates from the top-left corner.
    out[3 * ch] = a - bx * cx - by * cy;
    out[3 * ch + 1] = bx;
    out[3 * ch + 2] = by;
  }
  return out;
}
