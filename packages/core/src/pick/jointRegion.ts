import type { Skeleton, TriMesh } from '../types.ts';
import { locateTriangle } from './locateTriangle.ts';
import { partRegion } from './partRegion.ts';

/**
 * The region that turns about joint `pivotJoint` towards joint `tipJoint` (PAPER.md §4 step 4): `partRegion`
 * between the joints' triangles, each the skeleton's own (`jointTriangles`) or, where that is -1 or not a
 * triangle, the one holding the joint's position (the nearest when none holds it).
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down; posed joints are fine).
 * @param mesh The contour CDT the skeleton was built on (vertices image pixels, posed or not).
 * @param pivotJoint The joint the region turns about.
 * @param tipJoint The joint on the side that turns.
 * @param cuts Loop cuts of a mesh with holes (`[a0, b0, ...]` chord vertex ids), as `partRegion` takes them.
 * @returns The region's triangle ids, sorted ascending.
 * @example jointRegion(rig.skeleton, rig.mesh, 2, 5) // the triangles beyond joint 2 towards joint 5
 */
export function jointRegion(skeleton: Skeleton, mesh: TriMesh, pivotJoint: number, tipJoint: number, cuts?: Uint32Array): Uint32Array {
  const { joints } = skeleton;
  return partRegion(
    mesh,
    jointTriangle(skeleton, mesh, pivotJoint),
    jointTriangle(skeleton, mesh, tipJoint),
    joints[2 * pivotJoint],
    joints[2 * pivotJoint + 1],
    joints[2 * tipJoint],
    joints[2 * tipJoint + 1],
    cuts,
  );
}

/** The triangle holding joint `j`: the skeleton's own answer, or located by the joint's position when it is -1. */
function jointTriangle(skeleton: Skeleton, mesh: TriMesh, j: number): number {
  const t = j < skeleton.jointTriangles.length ? skeleton.jointTriangles[j] : -1;
  if (t >= 0 && t < mesh.triangles.length / 3) return t;
  return locateTriangle(mesh.vertices, mesh.triangles, skeleton.joints[2 * j], skeleton.joints[2 * j + 1]);
}
