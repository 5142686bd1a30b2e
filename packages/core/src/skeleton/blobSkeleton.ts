import type { ChordalAxis, Skeleton, TriMesh } from '../types.ts';
import { JointKind } from '../types.ts';
import { HoneError } from '../errors.ts';
import { triangleContains } from '../pick/triangleContains.ts';

/** How far towards the shape's extremes along its principal axis a blob's two end joints go. */
const blobReach = 0.75;

/**
 * The skeleton of a blob whose axis is a single vertex: one bone through that vertex along the shape's principal
 * axis, so that a click can still pick (and turn) the whole shape.
 *
 * The direction is the major eigenvector of the covariance of the mesh's vertices (the contour points); the two
 * end joints sit `blobReach` (three quarters) of the way from the axis vertex to the shape's extreme projections
 * on it, which keeps them inside any convex blob. The bone's path is the single axis vertex.
 *
 * @param axis The chordal axis (at least one vertex).
 * @param mesh The contour CDT, image pixels.
 * @param vertex The axis vertex to build on.
 * @throws HoneError `NO_SKELETON` when the mesh has no extent (fewer than two distinct points).
 * @example blobSkeleton(axis, mesh, 0).bones // Uint32Array [0, 1]
 */
export function blobSkeleton(axis: ChordalAxis, mesh: TriMesh, vertex: number): Skeleton {
  const cx = axis.vertices[2 * vertex];
  const cy = axis.vertices[2 * vertex + 1];
  const [dx, dy] = principalDirection(mesh.vertices, cx, cy);
  let low = 0;
  let high = 0;
  for (let i = 0; i < mesh.vertices.length; i += 2) {
    const t = (mesh.vertices[i] - cx) * dx + (mesh.vertices[i + 1] - cy) * dy;
    low = Math.min(low, t);
    high = Math.max(high, t);
  }
  if (!(high - low > 0)) throw new HoneError('NO_SKELETON', 'the shape has no extent: no bone can be built');
  const joints = new Float64Array([
    cx + dx * low * blobReach,
    cy + dy * low * blobReach,
    cx + dx * high * blobReach,
    cy + dy * high * blobReach,
  ]);
  const fallback = axis.vertexTriangles[vertex];
  return {
    joints,
    jointKinds: new Uint8Array([JointKind.end, JointKind.end]),
    jointTriangles: new Int32Array([
      locate(mesh, joints[0], joints[1], fallback),
      locate(mesh, joints[2], joints[3], fallback),
    ]),
    bones: new Uint32Array([0, 1]),
    bonePaths: new Uint32Array([vertex]),
    bonePathStarts: new Uint32Array([0, 1]),
  };
}

/** Unit major axis of the points' covariance about (cx, cy); x when the points are isotropic. */
function principalDirection(points: Float64Array, cx: number, cy: number): [number, number] {
  let sxx = 0;
  let sxy = 0;
  let syy = 0;
  for (let i = 0; i < points.length; i += 2) {
    const x = points[i] - cx;
    const y = points[i + 1] - cy;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  // Angle of the major eigenvector of [[sxx, sxy], [sxy, syy]].
  const angle = 0.5 * Math.atan2(2 * sxy, sxx - syy);
  return [Math.cos(angle), Math.sin(angle)];
}

/** A triangle holding (x, y), by a linear scan (blobs are small), or `fallback`. */
function locate(mesh: TriMesh, x: number, y: number, fallback: number): number {
  for (let t = 0; t < mesh.triangles.length / 3; t++) if (triangleContains(mesh.vertices, mesh.triangles, t, x, y)) return t;
  return fallback;
}
