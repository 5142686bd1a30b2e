import { HoneError } from '../errors.ts';
import { regionVertices } from './regionVertices.ts';

/**
 * Rotates a picked part about its pivot (the paper's forward kinematics), returning the deformed vertices.
 *
 * Every vertex of the region's triangles turns about (pivotX, pivotY) by `angle`; every other vertex keeps
 * its place. The region does not hold the pivot's own triangle (see `partRegion`): the pivot triangle's
 * vertices shared with the region move with it and its other vertices stay, so that hinge triangle
 * stretches between the moving part and the still body, as in the paper.
 *
 * Positive angles turn clockwise as seen on screen: in y-down image coordinates that is the standard
 * matrix [cos −sin; sin cos] applied to (x − px, y − py), so a point right of the pivot turned by +π/2
 * ends up below it (larger y).
 *
 * @param vertices `[x0, y0, x1, y1, ...]`, image pixels (origin top-left, y down); not modified.
 * @param triangles 3 vertex ids per triangle.
 * @param region Ids of the triangles that move (any order, repeats allowed).
 * @param pivotX Pivot x in image pixels.
 * @param pivotY Pivot y in image pixels.
 * @param angle Rotation in radians, positive = clockwise on screen.
 * @returns A new vertex array of the same layout.
 * @throws HoneError `BAD_COORDINATES` for a non-finite pivot; `BAD_ARGUMENT` for a non-finite angle or a
 *   region id that is not a triangle.
 * @example const deformed = rotatePart(mesh.vertices, mesh.triangles, part.triangles, px, py, Math.PI / 6);
 */
export function rotatePart(
  vertices: Float64Array,
  triangles: Uint32Array,
  region: Uint32Array,
  pivotX: number,
  pivotY: number,
  angle: number,
): Float64Array {
  if (!Number.isFinite(pivotX) || !Number.isFinite(pivotY)) {
    throw new HoneError('BAD_COORDINATES', `pivot (${pivotX}, ${pivotY}) is not a finite point`);
  }
  if (!Number.isFinite(angle)) throw new HoneError('BAD_ARGUMENT', `rotation angle ${angle} is not finite`);
  const moved = regionVertices(vertices.length >> 1, triangles, region);
  const out = Float64Array.from(vertices);
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  for (let v = 0; v < moved.length; v++) {
    if (!moved[v]) continue;
    const dx = vertices[2 * v] - pivotX;
    const dy = vertices[2 * v + 1] - pivotY;
    out[2 * v] = pivotX + cos * dx - sin * dy;
    out[2 * v + 1] = pivotY + sin * dx + cos * dy;
  }
  return out;
}
