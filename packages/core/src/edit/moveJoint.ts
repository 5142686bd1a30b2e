import type { TriMesh } from '../types.ts';
import type { WorkingSkeleton } from './toWorkingSkeleton.ts';
import { triangleHolding } from './triangleHolding.ts';

/**
 * Moves joint j to (x, y), in place, and gives it the triangle that holds it there. Its bones stay the same
 * (their axis paths too: a path says which part of the shape a bone runs along, not where its ends are).
 * @param w The working skeleton (image pixels); changed only when the move is made.
 * @param mesh The contour CDT the skeleton was built on.
 * @param j The joint.
 * @param x New x in image pixels.
 * @param y New y in image pixels.
 * @returns Null when done, else why not (the new place is outside the character).
 * @example moveJoint(w, rig.mesh, 3, 140, 92)
 */
export function moveJoint(w: WorkingSkeleton, mesh: TriMesh, j: number, x: number, y: number): string | null {
  const t = triangleHolding(mesh, x, y);
  if (t < 0) return `(${round(x)}, ${round(y)}) is outside the character`;
  w.joints[2 * j] = x;
  w.joints[2 * j + 1] = y;
  w.triangles[j] = t;
  return null;
}

function round(v: number): number {
  return Math.round(v * 10) / 10;
}
