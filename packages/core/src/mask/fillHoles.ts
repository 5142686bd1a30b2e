import { labelComponents } from './labelComponents.ts';

/**
 * Fills the holes of a 0/1 mask: every background piece (4-connected, the dual of 8-connected
 * foreground) that does not touch the picture's border becomes foreground.
 * @param mask `width * height` bytes, row-major, each 0 or 1 (not modified).
 * @returns A new `width * height` 0/1 mask without holes.
 * @example fillHoles(ring, 5, 5) // the ring's inside is now 1
 */
export function fillHoles(mask: Uint8Array, width: number, height: number): Uint8Array {
  const out = new Uint8Array(mask);
  const background = labelComponents(mask, width, height, 0, 4);
  const { runs, touchesBorder } = background;
  for (let k = 0; k < background.runCount; k++) {
    if (touchesBorder[runs[4 * k + 3]]) continue;
    const row = runs[4 * k] * width;
    out.fill(1, row + runs[4 * k + 1], row + runs[4 * k + 2]);
  }
  return out;
}
