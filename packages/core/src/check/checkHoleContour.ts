import type { Contour, Mask } from '../types.ts';
import { signedArea } from '../math/polygonArea.ts';
import { checkBoundary, floodNonPiece, floodPiece } from './checkContourShared.ts';

/**
 * Brute-force check that `hole` is the boundary of one hole of the foreground piece that holds its
 * first point, as `traceContours` promises; returns the problems found, empty when it is right.
 *
 * The hole region is flood-filled (4-connected, over every pixel not in the piece) from a non-piece
 * 4-neighbour of a contour point whose centre lies inside the contour polygon; it must not reach the
 * picture's border. Then the same boundary rules as `checkContour` apply with the hole region in place
 * of the outside, and the signed area must be negative (Hone's hole orientation).
 * @param mask The binary mask (1 = foreground), image pixels.
 * @param hole A hole contour, `[x0, y0, ...]` on pixel centres.
 * @returns Human-readable problems; `[]` when the hole contour is right.
 * @example traceContours(mask).holes.forEach((hole) => expect(checkHoleContour(mask, hole)).toEqual([]));
 */
export function checkHoleContour(mask: Mask, hole: Contour): string[] {
  const pts = hole.points;
  const n = pts.length >> 1;
  if (n < 3) return [`a hole contour needs at least 3 points, it has ${n}`];
  const { width: w, height: h, data } = mask;
  const x0 = pts[0];
  const y0 = pts[1];
  if (!Number.isInteger(x0) || !Number.isInteger(y0) || x0 < 0 || y0 < 0 || x0 >= w || y0 >= h || data[y0 * w + x0] === 0) {
    return [`the first point (${x0}, ${y0}) is not a foreground pixel`];
  }
  const inPiece = floodPiece(mask, x0, y0);
  const seed = findInsideSeed(mask, pts, inPiece);
  if (seed < 0) return ['no background pixel next to the contour lies inside it'];
  const region = floodNonPiece(mask, inPiece, [seed]);
  for (let x = 0; x < w; x++) {
    if (region[x] === 1 || region[(h - 1) * w + x] === 1) return ['the region inside the hole contour reaches the border'];
  }
  for (let y = 0; y < h; y++) {
    if (region[y * w] === 1 || region[y * w + w - 1] === 1) return ['the region inside the hole contour reaches the border'];
  }
  const problems = checkBoundary(mask, hole, inPiece, region, false);
  const area = signedArea(pts);
  if (area >= 0) problems.push(`the hole contour runs the wrong way (signed area ${area} >= 0)`);
  return problems;
}

/** A non-piece 4-neighbour of some contour point whose centre is inside the polygon (even-odd), or -1. */
function findInsideSeed(mask: Mask, pts: Float64Array, inPiece: Uint8Array): number {
  const { width: w, height: h } = mask;
  for (let i = 0; i < pts.length; i += 2) {
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const x = pts[i] + dx;
      const y = pts[i + 1] + dy;
      if (x < 0 || y < 0 || x >= w || y >= h || inPiece[y * w + x] === 1) continue;
      if (insidePolygon(pts, x, y)) return y * w + x;
    }
  }
  return -1;
}

function insidePolygon(pts: Float64Array, x: number, y: number): boolean {
  const n = pts.length >> 1;
  let inside = false;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = pts[2 * i];
    const yi = pts[2 * i + 1];
    const xj = pts[2 * j];
    const yj = pts[2 * j + 1];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}
