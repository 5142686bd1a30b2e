// Shared helpers of the mask tests: IoU, piece counting and picture painting.
import type { Picture } from '../../src/types.ts';
import { labelComponents } from '../../src/mask/labelComponents.ts';

/** Intersection over union of two 0/1 masks of the same size. */
export function iou(a: Uint8Array, b: Uint8Array): number {
  let inter = 0;
  let union = 0;
  for (let i = 0; i < a.length; i++) {
    inter += a[i] & b[i];
    union += a[i] | b[i];
  }
  return union === 0 ? 1 : inter / union;
}

/** Number of 8-connected foreground pieces. */
export function pieceCount(mask: Uint8Array, width: number, height: number): number {
  return labelComponents(mask, width, height, 1, 8).count;
}

/** Number of holes: 4-connected background pieces that do not touch the border. */
export function holeCount(mask: Uint8Array, width: number, height: number): number {
  const bg = labelComponents(mask, width, height, 0, 4);
  let holes = 0;
  for (let i = 0; i < bg.count; i++) if (!bg.touchesBorder[i]) holes++;
  return holes;
}

/** A picture filled with one RGBA colour. */
export function flatPicture(width: number, height: number, rgba: readonly number[]): Picture {
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) data.set(rgba, 4 * i);
  return { width, height, data };
}

/** Paints `rgba` into `picture` where `shape[y * width + x]` is 1. */
export function paint(picture: Picture, shape: Uint8Array, rgba: readonly number[]): void {
  for (let i = 0; i < shape.length; i++) if (shape[i]) (picture.data as Uint8Array).set(rgba, 4 * i);
}

/** A 0/1 mask of the pixels for which `inside(x, y)` holds. */
export function shapeMask(width: number, height: number, inside: (x: number, y: number) => boolean): Uint8Array {
  const m = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) m[y * width + x] = inside(x, y) ? 1 : 0;
  return m;
}

/** The 0/1 mask of alpha > 127. */
export function alphaReference(picture: Picture): Uint8Array {
  const m = new Uint8Array(picture.width * picture.height);
  for (let i = 0; i < m.length; i++) m[i] = picture.data[4 * i + 3] > 127 ? 1 : 0;
  return m;
}

/** A small deterministic pseudo-random generator (mulberry32), values in [0, 1). */
export function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
