import type { Mask, Picture } from '../types.ts';
import { adaptiveThreshold } from '../mask/adaptiveThreshold.ts';
import { squaredDistanceTransform } from '../mask/squaredDistanceTransform.ts';
import { longestStrokePath } from './longestStrokePath.ts';
import { thinStrokes } from './thinStrokes.ts';
import { signedArea } from '../math/polygonArea.ts';
import { slitSides } from './slitSides.ts';
import { insideRing } from './insideRing.ts';

/** Options of {@link findInnerLines}; every field has a default. */
export interface InnerLineOptions {
  /** Ink threshold in noise deviations of the paper (as `computeMask`'s `inkContrast`). Default 4.5. */
  readonly contrast?: number;
  /** Paper window as a fraction of the picture's larger side (as `computeMask`'s `inkWindow`). Default 1/16. */
  readonly window?: number;
  /** A line is kept when its length is at least this many times the shape's width where it lies. Default 1.25. */
  readonly minLengthRatio?: number;
  /** A line is kept when the distance between its ends is at most this fraction of its length (it turns back). Default 0.5. */
  readonly maxChordRatio?: number;
}

/** The inner lines found, and how far from the outline they were peeled. */
export interface InnerLines {
  /** One polyline per line, `[x0, y0, ...]` image pixels, along its outer edge (away from the part it outlines), points about 3 px apart. */
  readonly lines: Float64Array[];
  /** Ink within this many pixels of the outside was taken as the outline's own stroke and left out. */
  readonly gap: number;
}

/**
 * Finds the lines drawn inside a drawing's silhouette (the outline of an arm drawn over the body), to use as cuts.
 *
 * 1. Ink: pixels darker than the local paper (`adaptiveThreshold` on the darkest of R, G, B, as the ink mask does).
 * 2. Inner ink: ink in the filled mask farther than `gap` from the outside, `gap` = 2 × the stroke's half width
 *    (its 90th percentile over the ink) + the mask's growth (larger side / 275) + 2 px, so the outline's own
 *    stroke is peeled away and the lines that touch it are cut off just inside.
 * 3. Each 8-connected piece of inner ink is the OUTLINE OF A PART, not a fill, a face, a belt or hatching, when:
 *    - it is thin: no pixel deeper than 2 × the half width + 1 px inside it, and its area over its centre line's
 *      length is at most 4 × the half width + 1 px (crayon fills fail);
 *    - it is long: its longest centre-line path is at least `minLengthRatio` × the shape's width where it lies
 *      (twice the largest distance to the outside over its pixels): eyes, mouths and buttons are short;
 *    - it turns back: its ends are at most `maxChordRatio` × its length apart, as the outline of an arm folded
 *      across the body is (down one side, round the hand, back up the other), and a belt or a crease is not;
 *    - what it outlines is a part, not a strap: the line closed by its chord encloses a region whose mean width
 *      (area over half the length) is at least 4 stroke widths (a double-line belt or a streak in a crayon fill
 *      encloses a band about one stroke wide).
 *    A leg drawn over the other (one open line) is so left to a cut stroke.
 * 4. Each line's longest centre-line path (`thinStrokes`, `longestStrokePath`), every third pixel, moved off the
 *    part it outlines by the half width + 1 px: the slit then runs along the line's outer edge, so the drawn line
 *    goes with the part when it turns and leaves no trace on the body.
 * @param picture The drawing, straight RGBA.
 * @param mask Its filled foreground mask (same size), e.g. `computeMask`'s with method `'ink'`.
 * @param options See {@link InnerLineOptions}.
 * @returns The lines (possibly none) and the peeled gap in pixels. Never throws for a well-formed picture and mask.
 * @example const { lines } = findInnerLines(picture, rig.mask!); buildRig(picture, { cuts: lines, innerLines: false })
 */
export function findInnerLines(picture: Picture, mask: Mask, options: InnerLineOptions = {}): InnerLines {
  const { width, height } = picture;
  const n = width * height;
  const grey = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    const a = picture.data[o + 3] / 255;
    grey[i] = Math.round(255 - a * (255 - Math.min(picture.data[o], picture.data[o + 1], picture.data[o + 2])));
  }
  const radius = (options.window ?? 1 / 16) * Math.max(width, height);
  const ink = adaptiveThreshold(grey, width, height, { radius, contrast: options.contrast ?? 4.5 }).ink;
  for (let i = 0; i < n; i++) ink[i] &= mask.data[i];
  const half = strokeHalfWidth(ink, width, height);
  const toOutside = squaredDistanceTransform(mask.data, width, height, 0);
  const gap = 2 * half + extentOf(mask) / 275 + 2;
  const inkDepth = squaredDistanceTransform(ink, width, height, 0);
  const inner = new Uint8Array(n);
  for (let i = 0; i < n; i++) inner[i] = ink[i] && toOutside[i] > gap * gap ? 1 : 0;
  const minLengthRatio = options.minLengthRatio ?? 1.25;
  const lines: Float64Array[] = [];
  for (const piece of pieces(inner, width, height)) {
    let deepest = 0;
    let thickest = 0;
    for (const p of piece) {
      deepest = Math.max(deepest, toOutside[p]);
      thickest = Math.max(thickest, inkDepth[p]);
    }
    const minLength = minLengthRatio * 2 * Math.sqrt(deepest);
    const box = boxOf(piece, width);
    // Cheap rejections first: a fill (too thick) or a piece whose box cannot hold a line that long.
    if (Math.sqrt(thickest) > 2 * half + 1 || 2 * (box.w + box.h) < minLength) continue;
    const centre = thinStrokes(cropped(inner, width, box), box.w, box.h);
    const line: number[] = [];
    for (let i = 0; i < centre.length; i++) if (centre[i]) line.push(i);
    if (line.length < 2 || piece.length / line.length > 4 * half + 1) continue;
    const { path, length } = longestStrokePath(centre, box.w, line);
    const polyline = polylineOf(path, box);
    const chord = Math.hypot(polyline[0] - polyline[polyline.length - 2], polyline[1] - polyline[polyline.length - 1]);
    if (length < minLength || chord > (options.maxChordRatio ?? 0.5) * length) continue;
    if (Math.abs(signedArea(polyline)) / (length / 2) < 4 * 2 * half) continue;
    lines.push(outerEdge(polyline, half + 1));
  }
  return { lines, gap };
}

/** The polyline moved `offset` pixels to the side away from the region it encloses with its chord. */
function outerEdge(polyline: Float64Array, offset: number): Float64Array {
  const { left, right } = slitSides(polyline, 2 * offset);
  const m = 2 * ((polyline.length >> 2));
  return insideRing(polyline, left[m], left[m + 1]) ? right : left;
}

/** The 90th percentile over ink pixels of the distance to the nearest paper pixel: about half the stroke's width. */
function strokeHalfWidth(ink: Uint8Array, width: number, height: number): number {
  const d = squaredDistanceTransform(ink, width, height, 0);
  const values: number[] = [];
  for (let i = 0; i < ink.length; i++) if (ink[i]) values.push(d[i]);
  if (values.length === 0) return 1;
  values.sort((a, b) => a - b);
  return Math.sqrt(values[Math.floor(0.9 * (values.length - 1))]);
}

/** The larger side of the mask's bounding box in pixels. */
function extentOf(mask: Mask): number {
  let x0 = mask.width, x1 = -1, y0 = mask.height, y1 = -1;
  for (let y = 0; y < mask.height; y++) {
    for (let x = 0; x < mask.width; x++) {
      if (!mask.data[y * mask.width + x]) continue;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
  }
  return Math.max(0, x1 - x0 + 1, y1 - y0 + 1);
}

/** The 8-connected pieces of a 0/1 mask, each as its pixel ids. */
function pieces(mask: Uint8Array, width: number, height: number): number[][] {
  const seen = new Uint8Array(mask.length);
  const out: number[][] = [];
  for (let start = 0; start < mask.length; start++) {
    if (!mask[start] || seen[start]) continue;
    const piece = [start];
    seen[start] = 1;
    for (let k = 0; k < piece.length; k++) {
      const p = piece[k];
      const x = p % width;
      const y = (p / width) | 0;
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const nx = x + dx;
          const ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const q = ny * width + nx;
          if (mask[q] && !seen[q]) {
            seen[q] = 1;
            piece.push(q);
          }
        }
      }
    }
    out.push(piece);
  }
  return out;
}

/** Every third pixel of a path of ids in the box (both ends kept) as `[x0, y0, ...]` picture pixel centres. */
function polylineOf(path: number[], box: Box): Float64Array {
  const out: number[] = [];
  for (let k = 0; k < path.length; k++) {
    if (k % 3 !== 0 && k !== path.length - 1) continue;
    out.push(box.x + (path[k] % box.w), box.y + ((path[k] / box.w) | 0));
  }
  return Float64Array.from(out);
}

/** A pixel box with one pixel of margin all round (so thinning, which never touches a border, sees the whole piece). */
interface Box {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

function boxOf(piece: number[], width: number): Box {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const p of piece) {
    const x = p % width;
    const y = (p / width) | 0;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return { x: x0 - 1, y: y0 - 1, w: x1 - x0 + 3, h: y1 - y0 + 3 };
}

/** The box's part of a mask (pixels outside the picture read 0). */
function cropped(mask: Uint8Array, width: number, box: Box): Uint8Array {
  const out = new Uint8Array(box.w * box.h);
  const height = mask.length / width;
  for (let y = 0; y < box.h; y++) {
    const sy = box.y + y;
    if (sy < 0 || sy >= height) continue;
    for (let x = 0; x < box.w; x++) {
      const sx = box.x + x;
      if (sx >= 0 && sx < width) out[y * box.w + x] = mask[sy * width + sx];
    }
  }
  return out;
}
