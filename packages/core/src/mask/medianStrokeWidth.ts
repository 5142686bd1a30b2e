/**
 * How wide a mask's strokes are: over its pixels, the median of the shorter of the two runs through the pixel (the
 * horizontal and the vertical run of foreground it lies on). A line drawn in any direction but a diagonal gives its
 * width (a diagonal √2 times it), a silhouette the width of its body and limbs. Unlike the mean horizontal run, a
 * drawing's few long horizontal strokes (a belt, the top of an arm) do not outweigh its many short crossings.
 * Written by hand: two passes over the box, no library measures this.
 * @param mask `width * height` bytes, row-major, each 0 or 1 (not modified).
 * @param box `[x0, y0, x1, y1]`, image pixels, ends exclusive: where the foreground lies (the whole picture will do).
 * @returns Pixels; 0 when the box holds no foreground.
 * @example medianStrokeWidth(ringOfWidth3, 64, 64, [0, 0, 64, 64]) // 3
 */
export function medianStrokeWidth(mask: Uint8Array, width: number, height: number, box: readonly [number, number, number, number]): number {
  const [x0, y0, x1, y1] = [Math.max(0, box[0]), Math.max(0, box[1]), Math.min(width, box[2]), Math.min(height, box[3])];
  const boxWidth = x1 - x0;
  if (boxWidth <= 0 || y1 <= y0) return 0;
  // Vertical run lengths, box-local, row-major: each pixel of a run holds the run's length.
  const vertical = new Uint32Array(boxWidth * (y1 - y0));
  for (let x = x0; x < x1; x++) {
    let y = y0;
    while (y < y1) {
      if (!mask[y * width + x]) {
        y++;
        continue;
      }
      let end = y;
      while (end < y1 && mask[end * width + x]) end++;
      for (let k = y; k < end; k++) vertical[(k - y0) * boxWidth + x - x0] = end - y;
      y = end;
    }
  }
  // Histogram of the shorter run, capped at the box's larger side (no run is longer).
  const histogram = new Uint32Array(Math.max(boxWidth, y1 - y0) + 1);
  let total = 0;
  for (let y = y0; y < y1; y++) {
    const row = y * width;
    let x = x0;
    while (x < x1) {
      if (!mask[row + x]) {
        x++;
        continue;
      }
      let end = x;
      while (end < x1 && mask[row + end]) end++;
      for (let k = x; k < end; k++) histogram[Math.min(end - x, vertical[(y - y0) * boxWidth + k - x0])]++;
      total += end - x;
      x = end;
    }
  }
  let seen = 0;
  for (let w = 0; w < histogram.length; w++) {
    seen += histogram[w];
    if (2 * seen >= total && total > 0) return w;
  }
  return 0;
}
