// fitBorderGradient: a linear colour ramp fitted to the border, robust to a character touching it.
import { describe, expect, it } from 'vitest';
import { fitBorderGradient } from '../../src/mask/fitBorderGradient.ts';
import { flatPicture } from './helpers.ts';

/** A picture coloured by the ramp (r, g, b)(x, y) = base + dx·x + dy·y, rounded. */
function ramp(width: number, height: number, base: readonly number[], dx: readonly number[], dy: readonly number[]) {
  const picture = flatPicture(width, height, [0, 0, 0, 255]);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) for (let c = 0; c < 3; c++) (picture.data as Uint8Array)[4 * (y * width + x) + c] = Math.round(base[c] + dx[c] * x + dy[c] * y);
  }
  return picture;
}

describe('fitBorderGradient', () => {
  it('recovers a ramp within rounding, and calls it flat', () => {
    const found = fitBorderGradient(ramp(80, 60, [40, 100, 200], [0.5, -0.2, 0], [0.1, 0.8, -1]))!;
    const expected = [40, 0.5, 0.1, 100, -0.2, 0.8, 200, 0, -1];
    // Offsets within the rounding of the levels, slopes within a hundredth of a level per pixel.
    found.coefficients.forEach((c, i) => expect(Math.abs(c - expected[i]), `coefficient ${i}`).toBeLessThan(i % 3 === 0 ? 0.5 : 0.01));
    expect(found.flat).toBe(1);
  });

  it('leaves out a character touching the border (a dark block over a third of the bottom edge)', () => {
    const picture = ramp(90, 60, [200, 200, 200], [0, 0, 0], [0.5, 0.5, 0.5]);
    for (let y = 40; y < 60; y++) for (let x = 30; x < 60; x++) (picture.data as Uint8Array).set([20, 20, 20, 255], 4 * (y * 90 + x));
    const found = fitBorderGradient(picture)!;
    expect(Math.abs(found.coefficients[0] - 200)).toBeLessThan(0.5);
    expect(Math.abs(found.coefficients[2] - 0.5)).toBeLessThan(0.01);
    expect(found.flat).toBe(1);
  });

  it('finds grain not flat: ±3 levels of noise on a flat grey', () => {
    const picture = flatPicture(100, 80, [180, 180, 180, 255]);
    let seed = 3;
    for (let i = 0; i < 100 * 80 * 4; i++) {
      if (i % 4 === 3) continue;
      seed = (seed * 16807) % 2147483647;
      (picture.data as Uint8Array)[i] = 180 + Math.round((seed / 2147483647 - 0.5) * 6);
    }
    expect(fitBorderGradient(picture)!.flat).toBeLessThan(0.5);
  });
});
