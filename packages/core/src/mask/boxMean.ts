/**
 * Weighted mean of `values` over the (2·radius + 1)² square around every pixel, clipped to the
 * picture, by separable running sums (cost independent of the radius; all passes row-major).
 * @param values `width * height` samples, row-major.
 * @param weights `width * height` weights (e.g. 0/1 to leave pixels out), row-major; all 1 when omitted.
 * @param radius Half the window's side, in pixels.
 * @param fallback Written where the window's weights sum to 0 (`width * height`, row-major); 0 when omitted.
 * @returns A new `width * height` array of means, row-major.
 * @example boxMean(grey, w, h, 20) // local mean over 41 × 41 windows
 */
export function boxMean(
  values: ArrayLike<number>,
  width: number,
  height: number,
  radius: number,
  weights?: ArrayLike<number>,
  fallback?: ArrayLike<number>,
): Float64Array {
  const n = width * height;
  const weighted = new Float64Array(n);
  const counts = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const wt = weights ? weights[i] : 1;
    weighted[i] = values[i] * wt;
    counts[i] = wt;
  }
  const rowSums = slideRows(weighted, width, height, radius);
  const rowCounts = slideRows(counts, width, height, radius);
  const sums = slideColumns(rowSums, width, height, radius);
  const totals = slideColumns(rowCounts, width, height, radius);
  for (let i = 0; i < n; i++) sums[i] = totals[i] > 0 ? sums[i] / totals[i] : fallback ? fallback[i] : 0;
  return sums;
}

/** Sum over `[x − r, x + r]` along each row (clipped), by a running sum. */
function slideRows(a: Float64Array, width: number, height: number, r: number): Float64Array {
  const out = new Float64Array(a.length);
  for (let y = 0; y < height; y++) {
    const row = y * width;
    let s = 0;
    for (let x = 0; x < Math.min(r, width); x++) s += a[row + x];
    for (let x = 0; x < width; x++) {
      if (x + r < width) s += a[row + x + r];
      if (x - r - 1 >= 0) s -= a[row + x - r - 1];
      out[row + x] = s;
    }
  }
  return out;
}

/** Sum over `[y − r, y + r]` along each column (clipped), by running sums kept for a whole row at once. */
function slideColumns(a: Float64Array, width: number, height: number, r: number): Float64Array {
  const out = new Float64Array(a.length);
  const s = new Float64Array(width);
  for (let y = 0; y < Math.min(r, height); y++) for (let x = 0; x < width; x++) s[x] += a[y * width + x];
  for (let y = 0; y < height; y++) {
    const add = y + r < height ? (y + r) * width : -1;
    const sub = y - r - 1 >= 0 ? (y - r - 1) * width : -1;
    const row = y * width;
    for (let x = 0; x < width; x++) {
      let v = s[x];
      if (add >= 0) v += a[add + x];
      if (sub >= 0) v -= a[sub + x];
      s[x] = v;
      out[row + x] = v;
    }
  }
  return out;
}
