import { boxMean } from './boxMean.ts';

/** Options of `adaptiveThreshold`. */
export interface AdaptiveThresholdOptions {
  /** Half the side of the window over which the paper's brightness is averaged, in pixels. */
  readonly radius: number;
  /** A pixel is ink when it is darker than the local paper by more than this many noise deviations. */
  readonly contrast: number;
  /** Smallest noise deviation assumed, in grey levels (keeps clean digital pictures from over-detecting). */
  readonly minNoise?: number;
  /**
   * Optional `width * height` 0/1, row-major: the pixels that are paper or ink (a page in a wider photo). The others
   * count for nothing, as if the picture ended there, and are never ink. All pixels when omitted.
   */
  readonly region?: Uint8Array;
}

/** What `adaptiveThreshold` found. */
export interface AdaptiveThresholdResult {
  /** `width * height` bytes, row-major: 1 = ink (darker than the local paper), 0 = paper. */
  readonly ink: Uint8Array;
  /** The local paper brightness, `width * height` grey levels, row-major. */
  readonly paper: Float64Array;
  /** The paper's noise deviation in grey levels (a robust estimate: 1.4826 × median absolute deviation). */
  readonly noise: number;
}

/** Pixels darker than the running paper estimate by more than this are left out of the next estimate. */
const inkGuess = 8;

/**
 * Finds the ink of a photographed drawing: pixels clearly darker than the paper around them.
 *
 * The paper's brightness is a local mean that leaves out the pixels already judged ink (two rounds),
 * so wide dark strokes and coloured fills do not drag it down; the threshold is set in units of the
 * paper's own noise, so it adapts to the camera and the lighting rather than to a fixed grey level.
 * @param grey `width * height` grey levels (0 = black … 255 = white), row-major.
 * @example adaptiveThreshold(grey, w, h, { radius: 30, contrast: 4.5 }).ink
 */
export function adaptiveThreshold(
  grey: Uint8Array,
  width: number,
  height: number,
  options: AdaptiveThresholdOptions,
): AdaptiveThresholdResult {
  const n = width * height;
  const radius = Math.max(1, Math.round(options.radius));
  const region = options.region;
  let paper = boxMean(grey, width, height, radius, region);
  const keep = new Uint8Array(n);
  for (let round = 0; round < 2; round++) {
    for (let i = 0; i < n; i++) keep[i] = grey[i] > paper[i] - inkGuess && (!region || region[i]) ? 1 : 0;
    // Where a window holds no paper at all (inside a wide fill), the previous estimate stands.
    paper = boxMean(grey, width, height, radius, keep, paper);
  }
  const noise = Math.max(options.minNoise ?? 1, paperNoise(grey, paper, region));
  const cut = options.contrast * noise;
  const ink = new Uint8Array(n);
  for (let i = 0; i < n; i++) ink[i] = paper[i] - grey[i] > cut && (!region || region[i]) ? 1 : 0;
  return { ink, paper, noise };
}

/** Robust deviation of the paper pixels around their local mean, from a histogram of |grey − paper|. */
function paperNoise(grey: Uint8Array, paper: Float64Array, region?: Uint8Array): number {
  const bins = 256;
  const hist = new Float64Array(bins);
  let count = 0;
  // Every third pixel is plenty for a median, and avoids a full pass.
  for (let i = 0; i < grey.length; i += 3) {
    if (region && !region[i]) continue;
    const d = grey[i] - paper[i];
    if (d < -2 * inkGuess) continue; // clear ink is not paper noise
    const b = Math.min(bins - 1, Math.round(Math.abs(d) * 4)); // quarter-level bins
    hist[b]++;
    count++;
  }
  let seen = 0;
  for (let b = 0; b < bins; b++) {
    seen += hist[b];
    if (seen * 2 >= count) return (1.4826 * b) / 4;
  }
  return (1.4826 * (bins - 1)) / 4;
}
