import { HoneError } from '@hone/core';

/** A stroke file's content: `{"points": [[x, y], ...]}` in drawing order, canvas pixels, plus an optional canvas size. */
export interface StrokeFile {
  readonly points: Float64Array;
  readonly width: number;
  readonly height: number;
}

/**
 * Parses a stroke file (`{"points": [[x, y], ...], "width"?: n, "height"?: n}`); without a size the
 * canvas is the points' bounding box grown by 10 % on each side, from the origin.
 * @throws HoneError `NOT_A_STROKE` (not that JSON shape), `BAD_COORDINATES` (NaN, infinite or non-numbers).
 */
export function readStroke(text: string): StrokeFile {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    throw new HoneError('NOT_A_STROKE', 'not JSON: a stroke file is {"points": [[x, y], ...]}');
  }
  const list = (value as { points?: unknown } | null)?.points;
  if (!Array.isArray(list)) throw new HoneError('NOT_A_STROKE', 'a stroke file needs "points": [[x, y], ...]');
  const points = new Float64Array(list.length * 2);
  let maxX = 0;
  let maxY = 0;
  list.forEach((p: unknown, i: number) => {
    if (!Array.isArray(p) || p.length !== 2) throw new HoneError('NOT_A_STROKE', `point ${i} is not [x, y]`);
    const [x, y] = p as unknown[];
    // JSON has no NaN or Infinity: they arrive as null or as huge numbers (1e999 parses to Infinity).
    if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y)) {
      throw new HoneError('BAD_COORDINATES', `point ${i} has a coordinate that is not a finite number`);
    }
    points[2 * i] = x;
    points[2 * i + 1] = y;
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  });
  const size = value as { width?: unknown; height?: unknown };
  const width = Number.isInteger(size.width) && (size.width as number) > 0 ? (size.width as number) : Math.ceil(maxX * 1.1) + 1;
  const height = Number.isInteger(size.height) && (size.height as number) > 0 ? (size.height as number) : Math.ceil(maxY * 1.1) + 1;
  return { points, width, height };
}
