import type { Contour, Mask } from '../types.ts';
import { signedArea } from '../math/polygonArea.ts';
import { checkBoundary, floodNonPiece, floodPiece } from './checkContourShared.ts';

/**
 * Brute-force check that `contour` is the outer boundary of the mask's foreground piece that holds its
 * first point, as `traceContours` promises; returns the problems found, empty when it is right.
 *
 * The piece is flood-filled (8-connected) from the first point and its outside is flood-filled
 * (4-connected, over every pixel not in the piece) from the picture's border. Then: every contour
 * point is a piece pixel with a 4-neighbour outside (or on the picture's border); every such piece
 * pixel appears in the contour; consecutive points (the closing pair too) are distinct 8-neighbours;
 * and the signed area is not negative (Hone's outer orientation). Cost: linear in the picture's size.
 * @param mask The binary mask (1 = foreground), image pixels.
 * @param contour The outer contour, `[x0, y0, ...]` on pixel centres.
 * @returns Human-readable problems (at most about 20 listed); `[]` when the contour is right.
 * @example expect(checkContour(mask, traceContours(mask).outer)).toEqual([]);
 */
export function checkContour(mask: Mask, contour: Contour): string[] {
  const pts = contour.points;
  if (pts.length < 2) return ['the contour has no point'];
  const x0 = pts[0];
  const y0 = pts[1];
  const { width: w, height: h, data } = mask;
  if (!Number.isInteger(x0) || !Number.isInteger(y0) || x0 < 0 || y0 < 0 || x0 >= w || y0 >= h || data[y0 * w + x0] === 0) {
    return [`the first point (${x0}, ${y0}) is not a foreground pixel`];
  }
  const inPiece = floodPiece(mask, x0, y0);
  const seeds: number[] = [];
  for (let x = 0; x < w; x++) seeds.push(x, (h - 1) * w + x);
  for (let y = 0; y < h; y++) seeds.push(y * w, y * w + w - 1);
  const outside = floodNonPiece(mask, inPiece, seeds);
  const problems = checkBoundary(mask, contour, inPiece, outside, true);
  const area = signedArea(pts);
  if (area < 0) problems.push(`the outer contour runs the wrong way (signed area ${area} < 0)`);
  return problems;
}
