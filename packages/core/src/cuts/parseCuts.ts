import { HoneError } from '../errors.ts';

/**
 * Reads cut strokes from parsed JSON: `[[[x, y], ...], ...]`, one list of points per polyline, image pixels
 * (origin top-left, y down); also accepts `{ "cuts": [...] }`.
 * @param value The result of `JSON.parse` on a cuts file.
 * @param name The file's name, for messages.
 * @returns One `[x0, y0, x1, y1, ...]` Float64Array per polyline (an empty list gives none).
 * @throws HoneError `BAD_CUTS` when the value is not such a list, a polyline has under 2 points, or a point is
 *   not two finite numbers (the message names the polyline and point).
 * @example parseCuts(JSON.parse('[[[10, 20], [30, 40]]]')) // [Float64Array [10, 20, 30, 40]]
 */
export function parseCuts(value: unknown, name = 'cuts'): Float64Array[] {
  const list = isRecord(value) && 'cuts' in value ? value.cuts : value;
  if (!Array.isArray(list)) throw bad(name, 'expected [[[x, y], ...], ...], a list of polylines');
  return list.map((line: unknown, c: number) => {
    if (!Array.isArray(line) || line.length < 2) throw bad(name, `cut ${c} must be a list of at least 2 [x, y] points`);
    const out = new Float64Array(2 * line.length);
    line.forEach((p: unknown, i: number) => {
      if (!Array.isArray(p) || p.length !== 2 || !Number.isFinite(p[0]) || !Number.isFinite(p[1])) {
        throw bad(name, `cut ${c} point ${i} must be [x, y], two finite numbers`);
      }
      out[2 * i] = p[0];
      out[2 * i + 1] = p[1];
    });
    return out;
  });
}

function bad(name: string, why: string): HoneError {
  return new HoneError('BAD_CUTS', `${name} is not a cuts file: ${why}`);
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
