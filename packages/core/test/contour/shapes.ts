// Generated masks for the contour, polygon and stroke tests.
import type { Mask } from '../../src/types.ts';

/** A mask from rows of text: '#' = foreground, anything else = background. */
export function maskFromRows(rows: readonly string[]): Mask {
  const h = rows.length;
  const w = rows[0].length;
  const data = new Uint8Array(w * h);
  rows.forEach((row, y) => {
    for (let x = 0; x < w; x++) data[y * w + x] = row[x] === '#' ? 1 : 0;
  });
  return { width: w, height: h, data };
}

/** An empty mask. */
export function emptyMask(width: number, height: number): Mask {
  return { width, height, data: new Uint8Array(width * height) };
}

/** Sets the pixels whose centre is inside the disc. */
export function paintDisc(mask: Mask, cx: number, cy: number, r: number, value = 1): Mask {
  for (let y = 0; y < mask.height; y++) {
    for (let x = 0; x < mask.width; x++) if ((x - cx) ** 2 + (y - cy) ** 2 <= r * r) mask.data[y * mask.width + x] = value;
  }
  return mask;
}

/** Sets the pixels of the rectangle [x0, x1) × [y0, y1) (clipped). */
export function paintRect(mask: Mask, x0: number, y0: number, x1: number, y1: number, value = 1): Mask {
  for (let y = Math.max(0, y0); y < Math.min(mask.height, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(mask.width, x1); x++) mask.data[y * mask.width + x] = value;
  }
  return mask;
}

/** The mask rotated by 90° (pixel (x, y) goes to (h - 1 - y, x)). */
export function rotateMask90(mask: Mask): Mask {
  const { width: w, height: h } = mask;
  const out = emptyMask(h, w);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) out.data[x * h + (h - 1 - y)] = mask.data[y * w + x];
  return out;
}

/** The mask placed at (dx, dy) in a larger empty mask. */
export function translateMask(mask: Mask, dx: number, dy: number, width: number, height: number): Mask {
  const out = emptyMask(width, height);
  for (let y = 0; y < mask.height; y++) {
    for (let x = 0; x < mask.width; x++) out.data[(y + dy) * width + x + dx] = mask.data[y * mask.width + x];
  }
  return out;
}

/** A 1024 × 1024 five-lobed silhouette (a disc with a wavy rim), the speed benchmark's shape. */
export function bigSilhouette(): Mask {
  const m = emptyMask(1024, 1024);
  for (let y = 0; y < 1024; y++) {
    for (let x = 0; x < 1024; x++) {
      const r = 380 + 60 * Math.sin(5 * Math.atan2(y - 512, x - 512));
      if ((x - 512) ** 2 + (y - 512) ** 2 < r * r) m.data[y * 1024 + x] = 1;
    }
  }
  return m;
}

/** Two discs joined by a 1-pixel-wide, `length`-pixel-long horizontal neck. */
export function neckedDiscs(length = 3): Mask {
  const m = emptyMask(60 + length, 32);
  paintDisc(m, 14, 15, 12);
  paintDisc(m, 45 + length, 15, 12);
  paintRect(m, 26, 15, 34 + length, 16);
  return m;
}

/** Two squares that touch at one corner only (a diagonal 8-connection). */
export function diagonalBridge(): Mask {
  const m = emptyMask(24, 24);
  paintRect(m, 2, 2, 12, 12);
  paintRect(m, 12, 12, 22, 22);
  return m;
}

/** A deterministic pseudo-random generator (mulberry32). */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Largest distance from a point of `b` to its nearest point of `a` (points only, not edges). */
export function hausdorffOneWay(a: Float64Array, b: Float64Array): number {
  let worst = 0;
  for (let i = 0; i < b.length; i += 2) {
    let best = Infinity;
    for (let j = 0; j < a.length; j += 2) best = Math.min(best, (a[j] - b[i]) ** 2 + (a[j + 1] - b[i + 1]) ** 2);
    worst = Math.max(worst, best);
  }
  return Math.sqrt(worst);
}
