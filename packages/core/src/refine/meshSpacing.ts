import type { TriMesh } from '../types.ts';
import { contourRings } from './contourRings.ts';

/** Spacing at density 1 is this fraction of √area: about 900 interior vertices for any shape under the cap. */
const AREA_FRACTION = 1 / 28;
/** …and at most this fraction of the mean width 2A / P, so a thin limb still gets three rows of triangles. */
const WIDTH_FRACTION = 1 / 3;
/** Spacing bounds at density 1, in pixels: no sub-pixel triangles, and a big picture's texture bends smoothly. */
const MIN_SPACING = 1;
const MAX_SPACING = 8;

/**
 * The interior spacing (target edge length) of the deformation mesh, from the shape alone, not from how its contour
 * is sampled: `clamp(min(√A / 28, w / 3), 1, 8) / density` pixels, where A is the area inside the rings (the outline
 * less its holes) and `w = 2A / P` the shape's mean width (P the rings' total perimeter).
 *
 * At density 1 that is about 900 interior vertices for a shape up to √A ≈ 224 px (a sprite), the count growing as
 * the area beyond it (a 500 px drawing: about 3,000); the count grows as `density²`.
 * @param cdt The contour CDT (vertices `[x0, y0, ...]`, image pixels, origin top-left, y down; `neighbors` -1 on
 *   contour edges; the outline's points first, then each hole's, as `triangulatePolygon` numbers them).
 * @param density Linear density (> 0): the spacing is divided by it.
 * @param starts The CDT's contour rings (`contourRings`); computed when not given.
 * @returns The spacing in pixels and the area it was derived from in square pixels.
 * @throws HoneError `TRIANGULATION_FAILED` (from `contourRings`) when the boundary edges do not make rings.
 * @example meshSpacing(rig.mesh, 1).spacing // 8 on a 500 px drawing, about 2.2 on an 80 × 110 px sprite
 */
export function meshSpacing(cdt: TriMesh, density: number, starts: Uint32Array = contourRings(cdt)): { spacing: number; area: number } {
  const { perimeter, area } = ringMeasures(cdt.vertices, starts);
  const width = perimeter > 0 ? (2 * area) / perimeter : 0;
  const wanted = Math.min(Math.sqrt(area) * AREA_FRACTION, width * WIDTH_FRACTION);
  return { spacing: Math.min(Math.max(wanted, MIN_SPACING), MAX_SPACING) / density, area };
}

/** Total perimeter of the rings, and the area they enclose: the first ring's less the holes'. */
function ringMeasures(points: Float64Array, starts: Uint32Array): { perimeter: number; area: number } {
  let perimeter = 0;
  let area = 0;
  for (let r = 0; r + 1 < starts.length; r++) {
    let twice = 0;
    for (let i = starts[r], j = starts[r + 1] - 1; i < starts[r + 1]; j = i++) {
      perimeter += Math.hypot(points[2 * i] - points[2 * j], points[2 * i + 1] - points[2 * j + 1]);
      twice += points[2 * j] * points[2 * i + 1] - points[2 * i] * points[2 * j + 1];
    }
    area += (r === 0 ? 1 : -1) * Math.abs(twice) / 2;
  }
  return { perimeter, area: Math.max(0, area) };
}
