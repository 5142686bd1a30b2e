import { HoneError } from '../errors.ts';

/** Where image pixels land in an output frame: output = image · scale + offset. */
export interface FrameLayout {
  /** Output frame size in pixels. */
  readonly width: number;
  readonly height: number;
  /** Output pixels per image pixel. */
  readonly scale: number;
  /** Output position of the image origin, output pixels. */
  readonly offsetX: number;
  readonly offsetY: number;
}

/** Options of {@link fitLayout}. */
export interface FitOptions {
  /** Output width in pixels; default: the bounds' width plus margins at scale 1, at most `maxSide`. */
  readonly width?: number;
  /** Output height; default as width. Give both to fix the frame; give one and the other follows the bounds' aspect. */
  readonly height?: number;
  /** Empty border around the bounds as a fraction of their larger side (default 0.04). */
  readonly margin?: number;
  /** Longest side of a default-sized frame (default 512). */
  readonly maxSide?: number;
}

/**
 * Fits the box every frame's character covers into an output frame: uniformly scaled, centred.
 * @param bounds `[minX, minY, maxX, maxY]` in image pixels (e.g. the union of all posed meshes).
 * @param options Output size and margin.
 * @returns The layout.
 * @throws HoneError `BAD_ARGUMENT` for empty bounds or a size that is not a positive integer (≤ 8192).
 * @example fitLayout([10, 20, 310, 420], { width: 256, height: 256 })
 */
export function fitLayout(bounds: readonly [number, number, number, number], options: FitOptions = {}): FrameLayout {
  const [minX, minY, maxX, maxY] = bounds;
  if (!(maxX >= minX && maxY >= minY) || ![minX, minY, maxX, maxY].every(Number.isFinite)) {
    throw new HoneError('BAD_ARGUMENT', 'the character covers no pixels in any frame');
  }
  const pad = (options.margin ?? 0.04) * Math.max(maxX - minX, maxY - minY, 1);
  const boxW = maxX - minX + 2 * pad;
  const boxH = maxY - minY + 2 * pad;
  const maxSide = options.maxSide ?? 512;
  let { width, height } = options;
  if (width === undefined && height === undefined) {
    const s = Math.min(1, maxSide / Math.max(boxW, boxH));
    width = Math.max(1, Math.round(boxW * s));
    height = Math.max(1, Math.round(boxH * s));
  } else if (width === undefined) width = Math.max(1, Math.round((height! * boxW) / boxH));
  else if (height === undefined) height = Math.max(1, Math.round((width * boxH) / boxW));
  for (const side of [width, height!]) {
    if (!Number.isInteger(side) || side < 1 || side > 8192) throw new HoneError('BAD_ARGUMENT', `frame size ${side} is not an integer in [1, 8192]`);
  }
  const scale = Math.min(width / boxW, height! / boxH);
  return {
    width,
    height: height!,
    scale,
    offsetX: width / 2 - scale * (minX + maxX) / 2,
    offsetY: height! / 2 - scale * (minY + maxY) / 2,
  };
}
