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
  /**
   * Of the border pixels near the median colour (|ΔR| + |ΔG| + |ΔB| ≤ 24: the background's, not a character's
   * touching the border) and 8 px or more from a character's pixel along their side (JPEG rings round a character),
   * the share within 2 of it, 0 … 1: most of a flat digital background (even saved as JPEG), little of
   * photographed paper, however dim (its grain is everywhere).
   */
  readonly flat: number;
  /**
   * When under half the border lies near the median colour, or when the medians are not flat (`flat` under 0.5) but
   * the border's commonest colour is (0.6 or more): the same figures for that commonest colour, the spread over the
   * border pixels near it (`computeMask` uses them on a border that is no colour ramp).
   */
  readonly commonest?: Omit<BorderColour, 'commonest'>;
}

/**
 * Estimates the background colour from the outermost ring of pixels, robustly (medians), so that a
 * character touching the border in a few places does not change it.
 * @example estimateBorderColour(picture) // { r: 255, g: 255, b: 255, spread: 0, transparent: 0, flat: 1 } on white
 */
export function estimateBorderColour(picture: Picture): BorderColour {
  const { width, height, data } = picture;
  const hr = new Uint32Array(256);
  const hg = new Uint32Array(256);
  const hb = new Uint32Array(256);
  let transparent = 0;
  const ring = borderPixels(width, height);
  // The ring's colours, gathered once: the second pass reads them from here, not from all over the picture.
  const rgb = new Uint8Array(3 * ring.length);
  for (let k = 0; k < ring.length; k++) {
    const j = 4 * ring[k];
    if (data[j + 3] < 128) transparent++;
    hr[(rgb[3 * k] = data[j])]++;
    hg[(rgb[3 * k + 1] = data[j + 1])]++;
    hb[(rgb[3 * k + 2] = data[j + 2])]++;
  }
  const r = histogramMedian(hr);
  const g = histogramMedian(hg);
  const b = histogramMedian(hb);
  const hd = new Uint32Array(766);
  for (let k = 0; k < 3 * ring.length; k += 3) hd[Math.abs(rgb[k] - r) + Math.abs(rgb[k + 1] - g) + Math.abs(rgb[k + 2] - b)]++;
  const median = { r, g, b, spread: histogramMedian(hd), transparent, flat: flatShare(picture, r, g, b) };
  // A character covering about half the border or more (a small sprite cropped tight) pulls each channel's median
  // off the background: the border's commonest colour is then offered too, its spread taken over the border pixels
  // near it (ladyBug_walk, 61×34, saved as JPEG 90 on white: the medians give (251, 249, 230), 34 from white).
  // Near half, the medians can also land a few levels off a flat background, too far for `flat` to find it flat
  // (ladyBug_walk enlarged ×3, 183×102, JPEG 95 on white: medians (255, 254, 251), flat 0.06, read as a dim photo's
  // grain, IoU 0.31): the commonest colour is then offered when it is flat where the medians are not.
  const near = nearShare(rgb, r, g, b);
  if (near >= 0.5 && median.flat >= FLAT_MEDIANS) return median;
  const [cr, cg, cb] = commonestColour(rgb);
  // The background holds much of the border still; on a gradient of paper no colour does (a photo of blank paper).
  if (!(nearShare(rgb, cr, cg, cb) >= COMMONEST_SHARE)) return median;
  const flat = flatShare(picture, cr, cg, cb);
  if (near >= 0.5 && !(flat >= FLAT_COMMONEST)) return median;
  hd.fill(0);
  for (let k = 0; k < 3 * ring.length; k += 3) {
    const d = Math.abs(rgb[k] - cr) + Math.abs(rgb[k + 1] - cg) + Math.abs(rgb[k + 2] - cb);
    if (d <= NEAR) hd[d]++;
  }
  return { ...median, commonest: { r: cr, g: cg, b: cb, spread: histogramMedian(hd), transparent, flat } };
}

/** `flat` of the medians under which, on a border mostly near them, the commonest colour is looked at too. */
const FLAT_MEDIANS = 0.5;
/**
 * `flat` of the commonest colour from which it is offered on a border mostly near the medians: a flat colour. Grain
 * keeps photographed paper far under it (at most 0.35 round its medians, dimmed or not; paper clipped white by
 * overexposure is flat round its medians already).
 */
const FLAT_COMMONEST = 0.6;

/** The share of the ring's colours (`[r, g, b, ...]`) within `NEAR` of (r, g, b). */
function nearShare(rgb: Uint8Array, r: number, g: number, b: number): number {
  let count = 0;
  for (let k = 0; k < rgb.length; k += 3) if (Math.abs(rgb[k] - r) + Math.abs(rgb[k + 1] - g) + Math.abs(rgb[k + 2] - b) <= NEAR) count++;
  return count / Math.max(1, rgb.length / 3);
}

/**
 * The ring's commonest colour: the fullest cell of a 16-level-per-channel histogram, refined to the per-channel
 * medians of the ring's colours within `NEAR` of that cell's centre.
 */
function commonestColour(rgb: Uint8Array): [number, number, number] {
  const cells = new Uint32Array(16 * 16 * 16);
  let best = 0;
  for (let k = 0; k < rgb.length; k += 3) {
    const cell = ((rgb[k] >> 4) << 8) | ((rgb[k + 1] >> 4) << 4) | (rgb[k + 2] >> 4);
    if (++cells[cell] > cells[best]) best = cell;
  }
  const [cr, cg, cb] = [((best >> 8) << 4) + 8, (((best >> 4) & 15) << 4) + 8, ((best & 15) << 4) + 8];
  const hr = new Uint32Array(256);
  const hg = new Uint32Array(256);
  const hb = new Uint32Array(256);
  for (let k = 0; k < rgb.length; k += 3) {
    if (Math.abs(rgb[k] - cr) + Math.abs(rgb[k + 1] - cg) + Math.abs(rgb[k + 2] - cb) > NEAR) continue;
    hr[rgb[k]]++;
    hg[rgb[k + 1]]++;
    hb[rgb[k + 2]]++;
  }
  return [histogramMedian(hr), histogramMedian(hg), histogramMedian(hb)];
}

/** The least share of the border near its commonest colour for that colour to be offered as the background's. */
const COMMONEST_SHARE = 0.4;

/** Border pixels within this many pixels (along their side) of a character's pixel are left out of `flat`. */
const CLEAR = 8;
/** |ΔR| + |ΔG| + |ΔB| from the median colour beyond which a border pixel is a character's. */
const NEAR = 24;

/**
 * `BorderColour.flat`: of the border pixels near the median colour and at least `CLEAR` pixels along their side
 * from any pixel that is not (a character touching the border, and the ringing a JPEG leaves round it), the share
 * within 2 of it; the near pixels alone when none is that clear; 1 when none is near.
 */
function flatShare(picture: Picture, r: number, g: number, b: number): number {
  const { width, height, data } = picture;
  const distance = (i: number) => Math.abs(data[4 * i] - r) + Math.abs(data[4 * i + 1] - g) + Math.abs(data[4 * i + 2] - b);
  let [clear, clearFlat, near, nearFlat] = [0, 0, 0, 0];
  // The four sides, each as a run of pixels: start, step between neighbours, count.
  const sides: [number, number, number][] = [[0, 1, width], [(height - 1) * width, 1, width], [0, width, height], [width - 1, width, height]];
  for (const [start, step, count] of sides) {
    let lastFar = -Infinity;
    const distances = new Float64Array(count);
    const sinceFar = new Float64Array(count);
    for (let k = 0; k < count; k++) {
      distances[k] = distance(start + k * step);
      if (distances[k] > NEAR) lastFar = k;
      sinceFar[k] = k - lastFar;
    }
    lastFar = Infinity;
    for (let k = count - 1; k >= 0; k--) {
      const d = distances[k];
      if (d > NEAR) {
        lastFar = k;
        continue;
      }
      near++;
      if (d <= 2) nearFlat++;
      if (Math.min(sinceFar[k], lastFar - k) < CLEAR) continue;
      clear++;
      if (d <= 2) clearFlat++;
    }
  }
  return clear > 0 ? clearFlat / clear : near > 0 ? nearFlat / near : 1;
}

/**
 * The pixels of the picture's outermost ring, each once: a flat array to loop over (a callback per pixel
 * would cost more than the work done per pixel). Order: the top and bottom rows column by column, then the
 * left and right columns row by row.
 * @param width Picture width, pixels (> 0).
 * @param height Picture height, pixels (> 0).
 * @returns Pixel indices, row-major (`y * width + x`).
 * @example borderPixels(4, 3).length // 10
 */
export function borderPixels(width: number, height: number): Int32Array {
  const count = height > 1 && width > 1 ? 2 * width + 2 * (height - 2) : width * height;
  const ring = new Int32Array(count);
  let n = 0;
  for (let x = 0; x < width; x++) {
    ring[n++] = x;
    if (height > 1) ring[n++] = (height - 1) * width + x;
  }
  for (let y = 1; y < height - 1; y++) {
    ring[n++] = y * width;
    if (width > 1) ring[n++] = y * width + width - 1;
  }
  return ring;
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
