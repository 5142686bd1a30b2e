import type { TriMesh } from '../types.ts';
import { meshSpacing } from './meshSpacing.ts';

/**
 * About how many vertices `refineMesh(cdt, { density })` makes: the CDT's own vertices plus one interior point
 * per hexagonal-grid cell of the shape's area, `A / (0.866 h²)` with `h = meshSpacing(cdt, density)`. The interior
 * count grows as `density²`, so a caller aiming at N vertices takes `density = √((N − n) / (estimate(1) − n))`.
 * @param cdt The contour CDT (image pixels; see `meshSpacing`).
 * @param density Linear density (> 0).
 * @param starts The CDT's contour rings (`contourRings`); computed when not given.
 * @returns The estimated vertex count (not rounded).
 * @throws HoneError `TRIANGULATION_FAILED` (from `contourRings`) when the boundary edges do not make rings.
 * @example estimateRefinedVertices(rig.mesh, 1) // about 2,900 on char1
 */
export function estimateRefinedVertices(cdt: TriMesh, density: number, starts?: Uint32Array): number {
  const { spacing, area } = meshSpacing(cdt, density, starts);
  return (cdt.vertices.length >> 1) + area / (0.866 * spacing * spacing);
}
