import type { Picture } from '../types.ts';
import type { ColourRuns } from './colourRuns.ts';
import { pushRun } from './pushRun.ts';

/**
 * The runs of pixels whose colour differs from a linear background ramp (`fitBorderGradient`) by more than
 * `tolerance`, measured as |ΔR| + |ΔG| + |ΔB| (0 … 765): `colourRuns` for a background that changes across the
 * picture. Transparent pixels (alpha ≤ 127) are background and are counted.
 * @param picture RGBA, image pixels.
 * @param coefficients Per channel `[a, bx, by]` (9 numbers): the background at (x, y) is a + bx·x + by·y.
 * @param tolerance Largest |ΔR| + |ΔG| + |ΔB| of a background pixel.
 * @returns Runs sorted by row then column, and the count of transparent pixels.
 * @example rampRuns(sky, fitBorderGradient(sky)!.coefficients, 48).runCount
 */
export function rampRuns(picture: Picture, coefficients: Float64Array, tolerance: number): ColourRuns {
  const { width, height, data } = picture;
  const [r0, rx, ry, g0, gx, gy, b0, bx, by] = coefficients;
  let runs = new Int32Array(4 * 256);
  let runCount = 0;
  let transparent = 0;
  for (let y = 0; y < height; y++) {
    let start = -1;
    for (let x = 0, j = 4 * y * width; x <= width; x++, j += 4) {
      let foreground = false;
      if (x < width) {
        if (data[j + 3] < 128) transparent++;
        else {
          const d = Math.abs(data[j] - (r0 + rx * x + ry * y)) + Math.abs(data[j + 1] - (g0 + gx * x + gy * y)) + Math.abs(data[j + 2] - (b0 + bx * x + by * y));
          foreground = d > tolerance;
        }
      }
      if (foreground && start < 0) start = x;
      else if (!foreground && start >= 0) {
        runs = pushRun(runs, runCount++, y, start, x);
        start = -1;
      }
    }
  }
  return { runs, runCount, transparent };
}
