/** Squared distance standing in for "no source pixel anywhere": far beyond any picture's diagonal. */
const far = 1e20;

/**
 * Exact squared Euclidean distance from every pixel to the nearest pixel of `mask` equal to `value`
 * (Meijster's two phases: vertical distances by two sweeps over the rows, then Felzenszwalb &
 * Huttenlocher's lower envelope of parabolas along each row; O(width × height), all passes row-major).
 *
 * Only pixels inside the picture are sources: the outside is neither foreground nor background.
 * @param mask `width * height` bytes, row-major, each 0 or 1.
 * @param value The pixel value that counts as a source (distance 0).
 * @returns `width * height` squared distances in pixels², row-major; `1e20` where there is no source.
 * @example squaredDistanceTransform(mask.data, mask.width, mask.height, 1)[y * width + x] <= 4 // within 2 px of foreground
 */
export function squaredDistanceTransform(mask: Uint8Array, width: number, height: number, value: 0 | 1): Float64Array {
  const out = new Float64Array(width * height);
  // Phase 1: distance to the nearest source in the same column, downwards then upwards; rows are
  // swept whole so that memory is read in order.
  const none = width + height; // more than any in-picture distance
  const g = new Int32Array(width * height);
  for (let x = 0; x < width; x++) g[x] = mask[x] === value ? 0 : none;
  for (let y = 1; y < height; y++) {
    const row = y * width;
    for (let x = 0; x < width; x++) g[row + x] = mask[row + x] === value ? 0 : Math.min(none, g[row - width + x] + 1);
  }
  for (let y = height - 2; y >= 0; y--) {
    const row = y * width;
    for (let x = 0; x < width; x++) {
      const below = g[row + width + x] + 1;
      if (below < g[row + x]) g[row + x] = below;
    }
  }
  // Phase 2: along each row, the lower envelope of the parabolas (x - q)² + g(q)².
  const f = new Float64Array(width);
  const d = new Float64Array(width);
  const v = new Int32Array(width);
  const z = new Float64Array(width + 1);
  for (let y = 0; y < height; y++) {
    const row = y * width;
    for (let x = 0; x < width; x++) {
      const gx = g[row + x];
      f[x] = gx >= none ? far : gx * gx;
    }
    lowerEnvelope(f, width, d, v, z);
    out.set(d.subarray(0, width), row);
  }
  return out;
}

/** 1D squared distance transform of sampled function `f[0 .. n)` into `d`, using `v`, `z` as scratch. */
function lowerEnvelope(f: Float64Array, n: number, d: Float64Array, v: Int32Array, z: Float64Array): void {
  let k = -1;
  for (let q = 0; q < n; q++) {
    if (f[q] >= far) continue; // a point with no source adds no parabola
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -Infinity;
      z[1] = Infinity;
      continue;
    }
    let s = intersect(f, q, v[k]);
    while (s <= z[k]) {
      k--;
      if (k < 0) break;
      s = intersect(f, q, v[k]);
    }
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -Infinity;
      z[1] = Infinity;
      continue;
    }
    k++;
    v[k] = q;
    z[k] = s;
    z[k + 1] = Infinity;
  }
  if (k < 0) {
    for (let q = 0; q < n; q++) d[q] = far;
    return;
  }
  let j = 0;
  for (let q = 0; q < n; q++) {
    while (z[j + 1] < q) j++;
    const dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

/** Abscissa where the parabolas rooted at `q` and `p` cross. */
function intersect(f: Float64Array, q: number, p: number): number {
  return (f[q] + q * q - (f[p] + p * p)) / (2 * q - 2 * p);
}
