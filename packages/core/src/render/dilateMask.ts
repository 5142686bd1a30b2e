/**
 * Dilates a 0/1 mask by a (2r + 1)-pixel square: a pixel is set when any pixel within `radius` in x and in y is.
 * Separable (a row pass then a column pass), linear in the pixel count for any radius.
 * @param data `width * height` bytes, 0/1, row-major; not modified.
 * @param width Mask width in pixels.
 * @param height Mask height in pixels.
 * @param radius Radius in whole pixels (0 copies the mask).
 * @returns A new `width * height` 0/1 mask.
 * @example dilateMask(mask.data, mask.width, mask.height, 2)
 */
export function dilateMask(data: Uint8Array, width: number, height: number, radius: number): Uint8Array {
  const rows = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) spread(data, rows, y * width, 1, width, radius);
  const out = new Uint8Array(width * height);
  for (let x = 0; x < width; x++) spread(rows, out, x, width, height, radius);
  return out;
}

/** 1-D dilation of `count` samples from `start` with `stride`: marks every sample within `radius` of a set one. */
function spread(input: Uint8Array, output: Uint8Array, start: number, stride: number, count: number, radius: number): void {
  let last = -Infinity; // index of the last set sample seen, for the forward reach
  for (let i = 0; i < count; i++) {
    if (input[start + i * stride]) last = i;
    if (i - last <= radius) output[start + i * stride] = 1;
  }
  last = Infinity;
  for (let i = count - 1; i >= 0; i--) {
    if (input[start + i * stride]) last = i;
    if (last - i <= radius) output[start + i * stride] = 1;
  }
}
