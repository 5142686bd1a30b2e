/** A morphological operation with a disc of some radius. */
export type MorphologyOp = 'dilate' | 'erode' | 'close' | 'open';

/**
 * Dilates, erodes, closes (dilate then erode) or opens (erode then dilate) a 0/1 mask with a disc of
 * `radius` pixels, exactly, in time independent of the radius.
 *
 * A pixel is covered when some source pixel lies within Euclidean distance `radius` of it. The
 * outside of the picture counts as neither foreground nor background, so erosion does not eat
 * shapes that touch the border.
 * @param mask `width * height` bytes, row-major, each 0 or 1 (not modified).
 * @param radius Disc radius in pixels (≥ 0; 0 returns a copy).
 * @returns A new `width * height` 0/1 mask.
 * @example morphology(mask.data, mask.width, mask.height, 'close', 3) // bridges gaps up to ~6 px
 */
export function morphology(mask: Uint8Array, width: number, height: number, op: MorphologyOp, radius: number): Uint8Array {
  if (op === 'close') return grow(grow(mask, width, height, radius, 1), width, height, radius, 0);
  if (op === 'open') return grow(grow(mask, width, height, radius, 0), width, height, radius, 1);
  return grow(mask, width, height, radius, op === 'dilate' ? 1 : 0);
}

/**
 * Grows the pixels equal to `value` by a disc of `radius` (dilation of the 1s, or erosion when
 * `value` is 0).
 *
 * Two row-major phases: the vertical distance `g` from each pixel to the nearest source in its
 * column (capped just above the radius); then along each row every column `q` with `g(q) ≤ r`
 * covers the interval `|x − q| ≤ √(r² − g(q)²)`, marked in a difference array. A pixel is within
 * `r` of a source exactly when one of these intervals holds it.
 */
function grow(mask: Uint8Array, width: number, height: number, radius: number, value: 0 | 1): Uint8Array {
  const out = new Uint8Array(width * height);
  if (!(radius > 0)) {
    out.set(mask);
    return out;
  }
  const cap = Math.floor(radius) + 1; // any vertical distance ≥ cap covers nothing
  const half = new Int32Array(cap);
  const r2 = radius * radius;
  for (let g = 0; g < cap; g++) {
    // The largest h with h² + g² ≤ r², settled by exact integer squares rather than by sqrt's rounding.
    let h = Math.floor(Math.sqrt(Math.max(0, r2 - g * g)));
    while (h > 0 && h * h + g * g > r2) h--;
    while ((h + 1) * (h + 1) + g * g <= r2) h++;
    half[g] = h;
  }
  const g = verticalDistances(mask, width, height, value, cap);
  const diff = new Int32Array(width + 1);
  const inside = value;
  const outside = value === 1 ? 0 : 1;
  for (let y = 0; y < height; y++) {
    const row = y * width;
    diff.fill(0);
    for (let x = 0; x < width; x++) {
      const gx = g[row + x];
      if (gx >= cap) continue;
      const h = half[gx];
      diff[x - h < 0 ? 0 : x - h]++;
      diff[x + h + 1 > width ? width : x + h + 1]--;
    }
    let covered = 0;
    for (let x = 0; x < width; x++) {
      covered += diff[x];
      out[row + x] = covered > 0 ? inside : outside;
    }
  }
  return out;
}

/** Distance to the nearest pixel equal to `value` in the same column, capped at `cap`; rows swept whole, down then up. */
function verticalDistances(mask: Uint8Array, width: number, height: number, value: number, cap: number): Uint16Array {
  const g = new Uint16Array(width * height);
  for (let x = 0; x < width; x++) g[x] = mask[x] === value ? 0 : cap;
  for (let y = 1; y < height; y++) {
    const row = y * width;
    for (let x = 0; x < width; x++) {
      const above = g[row - width + x] + 1;
      g[row + x] = mask[row + x] === value ? 0 : above < cap ? above : cap;
    }
  }
  for (let y = height - 2; y >= 0; y--) {
    const row = y * width;
    for (let x = 0; x < width; x++) {
      const below = g[row + width + x] + 1;
      if (below < g[row + x]) g[row + x] = below;
    }
  }
  return g;
}
