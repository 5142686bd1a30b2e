import { labelRuns, type Components } from './labelRuns.ts';
import { pushRun } from './pushRun.ts';

export type { Components } from './labelRuns.ts';

/**
 * Labels the connected pieces of the pixels of `mask` that equal `value`, by run-length union-find.
 *
 * Runs are found with native `indexOf` scans, so empty stretches cost almost nothing.
 * @param mask `width * height` bytes, row-major, each 0 or 1.
 * @param value The pixel value whose pieces are labelled (0 or 1).
 * @param connectivity 8 (diagonal neighbours join) or 4.
 * @example labelComponents(mask.data, mask.width, mask.height, 1, 8).count
 */
export function labelComponents(mask: Uint8Array, width: number, height: number, value: 0 | 1, connectivity: 4 | 8): Components {
  const n = width * height;
  const other = value === 1 ? 0 : 1;
  let runs = new Int32Array(4 * 256);
  let runCount = 0;
  let p = 0;
  let nextOther = -1; // the first pixel at or after the current run that differs from `value`
  while (p < n) {
    const s = mask.indexOf(value, p);
    if (s < 0) break;
    const y = (s / width) | 0;
    const rowEnd = (y + 1) * width;
    // The end of a run that reaches past its row is found once and reused by the rows below,
    // so a wide block of pixels is scanned only once.
    if (nextOther < s) {
      nextOther = mask.indexOf(other, s);
      if (nextOther < 0) nextOther = n;
    }
    const e = nextOther < rowEnd ? nextOther : rowEnd;
    runs = pushRun(runs, runCount++, y, s - y * width, e - y * width);
    p = e;
  }
  return labelRuns({ runs, runCount }, width, height, connectivity);
}
