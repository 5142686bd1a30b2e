import { findEdgeConflicts } from './findEdgeConflicts.ts';
import type { ResampledOutline } from './resampleEvenly.ts';

/** Rounds of refinement before falling back to the source outline itself. */
const maxRounds = 48;

/**
 * Makes a simplified outline simple again by giving back, only where its edges conflict, the source
 * points they replaced: each conflicting edge gets the source points lying strictly between its two
 * end positions, and an edge with none between them loses its end points that are not source points.
 * Every round adds source points or drops resampled ones, so it ends; at worst it returns the source
 * outline, which the caller makes simple (see `separateRepeatedPoints`).
 * @param source `[x0, y0, ...]`, image pixels, the simple closed outline that was simplified.
 * @param outline The simplified outline and each point's position along `source` (see `resampleEvenly`).
 * @returns A simple polygon `[x0, y0, ...]`: the outline itself when it was already simple.
 * @example refineUntilSimple(source, resampleEvenly(source, kept, 4))
 */
export function refineUntilSimple(source: Float64Array, outline: ResampledOutline): Float64Array {
  let conflicts = findEdgeConflicts(outline.points);
  if (conflicts.length === 0) return outline.points;
  const n = source.length >> 1;
  let xs = Array.from({ length: outline.positions.length }, (_, k) => outline.points[2 * k]);
  let ys = Array.from({ length: outline.positions.length }, (_, k) => outline.points[2 * k + 1]);
  let pos = Array.from(outline.positions);
  for (let round = 0; round < maxRounds && conflicts.length > 0; round++) {
    const m = pos.length;
    const bad = new Uint8Array(m);
    for (const e of conflicts) bad[e] = 1;
    const nx: number[] = [];
    const ny: number[] = [];
    const np: number[] = [];
    for (let k = 0; k < m; k++) {
      const p0 = pos[k];
      const p1 = k + 1 < m ? pos[k + 1] : pos[0] + n;
      const inner0 = Math.floor(p0) + 1;
      const inner1 = Math.ceil(p1) - 1;
      // A resampled (non-source) end of a bad edge with no source point to give back is dropped.
      const prevBad = bad[(k + m - 1) % m] === 1;
      const prevPos = k > 0 ? pos[k - 1] : pos[m - 1] - n;
      const keep = Number.isInteger(p0) || !((bad[k] === 1 && inner0 > inner1) || (prevBad && emptyBetween(prevPos, p0)));
      if (keep) {
        nx.push(xs[k]);
        ny.push(ys[k]);
        np.push(p0);
      }
      if (bad[k] === 1) {
        for (let s = inner0; s <= inner1; s++) {
          const i = s % n;
          nx.push(source[2 * i]);
          ny.push(source[2 * i + 1]);
          np.push(s >= n ? s - n : s);
        }
      }
    }
    ({ xs, ys, pos } = rotateToAscending(nx, ny, np));
    const pts = new Float64Array(2 * pos.length);
    for (let k = 0; k < pos.length; k++) {
      pts[2 * k] = xs[k];
      pts[2 * k + 1] = ys[k];
    }
    if (pos.length < 3) break;
    conflicts = findEdgeConflicts(pts);
    if (conflicts.length === 0) return pts;
  }
  return source;
}

/** True when no integer lies strictly between the positions a < b. */
function emptyBetween(a: number, b: number): boolean {
  return Math.floor(a) + 1 > Math.ceil(b) - 1;
}

/** Positions wrap once past the end when source points after the last one are appended: rotate them to ascending order. */
function rotateToAscending(xs: number[], ys: number[], pos: number[]): { xs: number[]; ys: number[]; pos: number[] } {
  let start = 0;
  for (let k = 1; k < pos.length; k++) if (pos[k] < pos[k - 1]) start = k;
  if (start === 0) return { xs, ys, pos };
  const rot = <T>(a: T[]): T[] => a.slice(start).concat(a.slice(0, start));
  return { xs: rot(xs), ys: rot(ys), pos: rot(pos) };
}
