/**
 * Fills the unknown pixels of an RGBA image smoothly from the known ones (pyramid push-pull).
 *
 * Pull: halve the image level by level, each coarse pixel the weighted mean of its 2×2 children, weights
 * summed and capped at 1. Push: from the coarsest level down, every pixel that is not fully known takes
 * the rest of its weight from the bilinearly upsampled coarser level. Each unknown pixel so gets the
 * colour (and alpha) of the nearest known pixels, blurred with distance: paper stays paper, a transparent
 * background stays transparent. Known pixels are left exactly as they are.
 *
 * @param data Straight RGBA, `width * height * 4` bytes, modified in place at unknown pixels only.
 * @param width Image width in pixels.
 * @param height Image height in pixels.
 * @param known `width * height` bytes: 1 = keep and use as a source, 0 = fill.
 * @param fill `width * height` bytes: 1 = write the filled colour here (usually the complement of `known`).
 * @example pushPullFill(out.data, w, h, outsideMask, insideMask)
 */
export function pushPullFill(
  data: Uint8Array | Uint8ClampedArray,
  width: number,
  height: number,
  known: Uint8Array,
  fill: Uint8Array,
): void {
  const levels: Level[] = [baseLevel(data, width, height, known)];
  while (levels[levels.length - 1].width > 1 || levels[levels.length - 1].height > 1) {
    levels.push(pull(levels[levels.length - 1]));
  }
  const top = levels[levels.length - 1];
  // Nothing known anywhere: fill with transparent black.
  if (top.weight[0] > 0) normalise(top);
  for (let k = levels.length - 2; k >= 0; k--) push(levels[k], levels[k + 1]);
  const base = levels[0];
  for (let i = 0; i < width * height; i++) {
    if (!fill[i]) continue;
    data[4 * i] = (base.colour[4 * i] + 0.5) | 0;
    data[4 * i + 1] = (base.colour[4 * i + 1] + 0.5) | 0;
    data[4 * i + 2] = (base.colour[4 * i + 2] + 0.5) | 0;
    data[4 * i + 3] = (base.colour[4 * i + 3] + 0.5) | 0;
  }
}

/** One pyramid level: weight-premultiplied RGBA (`colour`, 4 per pixel) and weights in [0, 1]. */
interface Level {
  readonly width: number;
  readonly height: number;
  readonly colour: Float32Array;
  readonly weight: Float32Array;
}

function baseLevel(data: Uint8Array | Uint8ClampedArray, width: number, height: number, known: Uint8Array): Level {
  const colour = new Float32Array(4 * width * height);
  const weight = new Float32Array(width * height);
  for (let i = 0; i < width * height; i++) {
    if (!known[i]) continue;
    weight[i] = 1;
    colour[4 * i] = data[4 * i];
    colour[4 * i + 1] = data[4 * i + 1];
    colour[4 * i + 2] = data[4 * i + 2];
    colour[4 * i + 3] = data[4 * i + 3];
  }
  return { width, height, colour, weight };
}

/** The next coarser level: sums of 2×2 children, weight capped at 1 (colour scaled with it). */
function pull(fine: Level): Level {
  const width = (fine.width + 1) >> 1;
  const height = (fine.height + 1) >> 1;
  const colour = new Float32Array(4 * width * height);
  const weight = new Float32Array(width * height);
  const fc = fine.colour;
  const fw = fine.weight;
  for (let y = 0; y < fine.height; y++) {
    const row = (y >> 1) * width;
    for (let x = 0, i = y * fine.width; x < fine.width; x++, i++) {
      if (fw[i] === 0) continue;
      const j = row + (x >> 1);
      weight[j] += fw[i];
      colour[4 * j] += fc[4 * i];
      colour[4 * j + 1] += fc[4 * i + 1];
      colour[4 * j + 2] += fc[4 * i + 2];
      colour[4 * j + 3] += fc[4 * i + 3];
    }
  }
  for (let j = 0; j < width * height; j++) {
    if (weight[j] <= 1) continue;
    const scale = 1 / weight[j];
    weight[j] = 1;
    colour[4 * j] *= scale;
    colour[4 * j + 1] *= scale;
    colour[4 * j + 2] *= scale;
    colour[4 * j + 3] *= scale;
  }
  return { width, height, colour, weight };
}

/** Divides a level's colour by its weight and sets every weight to 1 (its pixels are then plain colours). */
function normalise(level: Level): void {
  for (let j = 0; j < level.weight.length; j++) {
    const w = level.weight[j];
    if (w > 0 && w !== 1) for (let c = 0; c < 4; c++) level.colour[4 * j + c] /= w;
    level.weight[j] = 1;
  }
}

/** Completes every partly known pixel of `fine` from the (already complete) coarser level, bilinearly. */
function push(fine: Level, coarse: Level): void {
  const cw = coarse.width;
  const ch = coarse.height;
  const cc = coarse.colour;
  // Fine pixel centre x sits at coarse coordinate x / 2 - 0.25; precompute each column's two taps.
  const x0s = new Int32Array(fine.width);
  const x1s = new Int32Array(fine.width);
  const fxs = new Float32Array(fine.width);
  for (let x = 0; x < fine.width; x++) {
    const cx = Math.min(cw - 1, Math.max(0, x * 0.5 - 0.25));
    x0s[x] = cx | 0;
    x1s[x] = Math.min(cw - 1, x0s[x] + 1);
    fxs[x] = cx - x0s[x];
  }
  for (let y = 0; y < fine.height; y++) {
    const cy = Math.min(ch - 1, Math.max(0, y * 0.5 - 0.25));
    const y0 = cy | 0;
    const fy = cy - y0;
    const r0 = y0 * cw;
    const r1 = Math.min(ch - 1, y0 + 1) * cw;
    for (let x = 0, i = y * fine.width; x < fine.width; x++, i++) {
      const rest = 1 - fine.weight[i];
      if (rest <= 0) continue;
      const fx = fxs[x];
      const w00 = rest * (1 - fx) * (1 - fy), w10 = rest * fx * (1 - fy), w01 = rest * (1 - fx) * fy, w11 = rest * fx * fy;
      const j00 = 4 * (r0 + x0s[x]), j10 = 4 * (r0 + x1s[x]), j01 = 4 * (r1 + x0s[x]), j11 = 4 * (r1 + x1s[x]);
      const o = 4 * i;
      fine.colour[o] += cc[j00] * w00 + cc[j10] * w10 + cc[j01] * w01 + cc[j11] * w11;
      fine.colour[o + 1] += cc[j00 + 1] * w00 + cc[j10 + 1] * w10 + cc[j01 + 1] * w01 + cc[j11 + 1] * w11;
      fine.colour[o + 2] += cc[j00 + 2] * w00 + cc[j10 + 2] * w10 + cc[j01 + 2] * w01 + cc[j11 + 2] * w11;
      fine.colour[o + 3] += cc[j00 + 3] * w00 + cc[j10 + 3] * w10 + cc[j01 + 3] * w01 + cc[j11 + 3] * w11;
      fine.weight[i] = 1;
    }
  }
}
