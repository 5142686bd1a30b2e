/**
 * Thins strokes to one-pixel-wide centre lines (Zhang & Suen's two-subiteration thinning, 8-connected result).
 *
 * A pixel is peeled when it has 2 … 6 set neighbours, exactly one 0→1 transition around it, and (alternately)
 * its east/south or west/north side is open; repeated until nothing changes. Connectivity and line ends are kept.
 * @param mask `width * height` bytes, row-major, 1 = stroke; not modified.
 * @param width Width in pixels.
 * @param height Height in pixels.
 * @returns A new `width * height` 0/1 mask of the centre lines. Never throws.
 * @example thinStrokes(bar, 20, 5) // a 20×3 bar becomes a one-pixel line
 */
export function thinStrokes(mask: Uint8Array, width: number, height: number): Uint8Array {
  const out = new Uint8Array(mask);
  const peel: number[] = [];
  for (let changed = true; changed; ) {
    changed = false;
    for (const pass of [0, 1]) {
      peel.length = 0;
      for (let y = 1; y < height - 1; y++) {
        for (let x = 1; x < width - 1; x++) {
          const i = y * width + x;
          if (out[i] && peelable(out, i, width, pass)) peel.push(i);
        }
      }
      for (const i of peel) out[i] = 0;
      if (peel.length > 0) changed = true;
    }
  }
  // Pixels on the picture's border are never peeled by the 3×3 test: clear them (strokes there are outline, not inner).
  for (let x = 0; x < width; x++) out[x] = out[(height - 1) * width + x] = 0;
  for (let y = 0; y < height; y++) out[y * width] = out[y * width + width - 1] = 0;
  return out;
}

/** Zhang–Suen's test for pixel i (not on the border) in subiteration `pass`. */
function peelable(m: Uint8Array, i: number, w: number, pass: number): boolean {
  // Neighbours P2 … P9 clockwise from north (y down: north is i − w).
  const p2 = m[i - w], p3 = m[i - w + 1], p4 = m[i + 1], p5 = m[i + w + 1];
  const p6 = m[i + w], p7 = m[i + w - 1], p8 = m[i - 1], p9 = m[i - w - 1];
  const count = p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9;
  if (count < 2 || count > 6) return false;
  const ring = [p2, p3, p4, p5, p6, p7, p8, p9, p2];
  let transitions = 0;
  for (let k = 0; k < 8; k++) if (ring[k] === 0 && ring[k + 1] === 1) transitions++;
  if (transitions !== 1) return false;
  return pass === 0 ? p2 * p4 * p6 === 0 && p4 * p6 * p8 === 0 : p2 * p4 * p8 === 0 && p2 * p6 * p8 === 0;
}
