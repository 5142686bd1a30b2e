import type { Picture } from '../types.ts';

/** The colour of a picture's border and how much the border varies around it. */
export interface BorderColour {
  /** Median red, green and blue of the border pixels, 0 … 255 each. */
  readonly r: number;
  readonly g: number;
  readonly b: number;
  /** Median over the border pixels of |ΔR| + |ΔG| + |ΔB| from that colour: ~0 for a flat colour, ≥ 10 for photographed paper. */
  readonly spread: number;
  /** How many border pixels are transparent (alpha ≤ 127). */
  readonly transparent: number;
}

/**
 * Estimates the background colour from the outermost ring of pixels, robustly (medians), so that a
 * character touching the border in a few places does not change it.
 * @example estimateBorderColour(picture) // { r: 255, g: 255, b: 255, spread: 0 } on white
 */
export function estimateBorderColour(picture: Picture): BorderColour {
  const { width, height, data } = picture;
  const hr = new Uint32Array(256);
  const hg = new Uint32Array(256);
  const hb = new Uint32Array(256);
  let transparent = 0;
  forEachBorderPixel(width, height, (i) => {
    if (data[4 * i + 3] < 128) transparent++;
    hr[data[4 * i]]++;
    hg[data[4 * i + 1]]++;
    hb[data[4 * i + 2]]++;
  });
  const r = histogramMedian(hr);
  const g = histogramMedian(hg);
  const b = histogramMedian(hb);
  const hd = new Uint32Array(766);
  forEachBorderPixel(width, height, (i) => {
    hd[Math.abs(data[4 * i] - r) + Math.abs(data[4 * i + 1] - g) + Math.abs(data[4 * i + 2] - b)]++;
  });
  return { r, g, b, spread: histogramMedian(hd), transparent };
}

/**
 * Calls `visit` once with the index (row-major, `y * width + x`) of each pixel of the outermost ring.
 * @example forEachBorderPixel(4, 3, (i) => ring.push(i)) // 10 pixels
 */
export function forEachBorderPixel(width: number, height: number, visit: (i: number) => void): void {
  for (let x = 0; x < width; x++) {
    visit(x);
    if (height > 1) visit((height - 1) * width + x);
  }
  for (let y = 1; y < height - 1; y++) {
    visit(y * width);
    if (width > 1) visit(y * width + width - 1);
  }
}

function histogramMedian(hist: Uint32Array): number {
  let total = 0;
  for (let i = 0; i < hist.length; i++) total += hist[i];
  let seen = 0;
  for (let i = 0; i < hist.length; i++) {
    seen += hist[i];
    if (2 * seen >= total) return i;
  }
  return 0;
}
