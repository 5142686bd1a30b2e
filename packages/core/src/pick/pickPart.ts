import type { ClassifiedMesh, PickedPart, Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';
import { segmentParameter } from '../math/segmentParameter.ts';
import { pickBonePart } from './pickBonePart.ts';

/**
 * Picks the part a click at (x, y) moves, by the paper's rule (PAPER.md §4).
 *
 * 1. Candidate bones AB: the perpendicular from P falls on AB, i.e. (P−A)·(B−A) ≥ 0 and (P−B)·(A−B) ≥ 0.
 * 2. Of the candidates, the one with the shortest perpendicular from P (ties: the lower bone id).
 *    With no candidate at all, the bone nearest P by point-segment distance, and `fallback: true`.
 * 3. Pivot = the bone's end farther from P, tip = the other. On an exact tie the pivot is the end that
 *    is not an end joint (the limb turns about its branch point), else the bone's first joint.
 * 4. Region = the triangles reached from the pivot's triangle through its edge facing the tip: in the
 *    contour CDT's tree adjacency, the component holding the tip's triangle once the pivot's triangle
 *    is removed (see {@link partRegion}). Precisely:
 *    - the joints' triangles are `skeleton.jointTriangles`; where that is -1 (or not a triangle), the
 *      triangle holding the joint's position, or the nearest one when none holds it ({@link locateTriangle});
 *    - the pivot's own triangle is not in the region: it is the hinge, and stretches when the part turns;
 *    - pivot and tip in the same triangle: the region is what lies beyond the edge that the ray from the
 *      pivot through the tip leaves that triangle by (empty when that edge is on the contour);
 *    - an empty mesh gives an empty region;
 *    - a mesh with holes: each loop of the adjacency is cut at one chord (`cuts` when not empty; by default
 *      where the loop is thinnest away from the picked bone, see {@link partRegion}), so the region is still
 *      one side of the pivot's triangle.
 *
 * @param skeleton The skeleton (joints in image pixels, origin top-left, y down).
 * @param mesh The contour-only classified CDT the skeleton was built on.
 * @param x Click x in image pixels.
 * @param y Click y in image pixels.
 * @param cuts Loop cuts of a mesh with holes (`Rig.loopCuts`, `[a0, b0, ...]` chord vertex ids); absent or empty: automatic.
 * @returns The bone, pivot and tip joints, the sorted region triangle ids, and the fallback flag.
 * @throws HoneError `NO_SKELETON` when the skeleton has no bone; `BAD_COORDINATES` when x or y is not finite.
 * @example const part = pickPart(rig.skeleton, rig.mesh, 120, 85); part.triangles
 */
export function pickPart(skeleton: Skeleton, mesh: ClassifiedMesh, x: number, y: number, cuts?: Uint32Array): PickedPart {
  if (!Number.isFinite(x) || !Number.isFinite(y)) {
    throw new HoneError('BAD_COORDINATES', `click (${x}, ${y}) is not a finite point`);
  }
  if (skeleton.bones.length < 2) throw new HoneError('NO_SKELETON', 'the skeleton has no bone to pick');
  let bone = nearestCandidate(skeleton, x, y);
  const fallback = bone < 0;
  if (fallback) bone = nearestBone(skeleton, x, y);
  return pickBonePart(skeleton, mesh, bone, x, y, fallback, cuts);
}

/** The candidate bone (both dot products ≥ 0) with the shortest perpendicular from (x, y), or -1. */
function nearestCandidate(skeleton: Skeleton, x: number, y: number): number {
  const { bones, joints } = skeleton;
  let best = -1;
  let bestDistance = Infinity;
  for (let k = 0; k < bones.length >> 1; k++) {
    const ax = joints[2 * bones[2 * k]];
    const ay = joints[2 * bones[2 * k] + 1];
    const bx = joints[2 * bones[2 * k + 1]];
    const by = joints[2 * bones[2 * k + 1] + 1];
    const ex = bx - ax;
    const ey = by - ay;
    if ((x - ax) * ex + (y - ay) * ey < 0) continue;
    if ((x - bx) * -ex + (y - by) * -ey < 0) continue;
    const length = Math.hypot(ex, ey);
    // A zero-length bone passes both tests; its "perpendicular" is the distance to its point.
    const distance = length > 0 ? Math.abs(ex * (y - ay) - ey * (x - ax)) / length : Math.hypot(x - ax, y - ay);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = k;
    }
  }
  return best;
}

/** The bone nearest (x, y) by point-segment distance (ties: the lower bone id). */
function nearestBone(skeleton: Skeleton, x: number, y: number): number {
  const { bones, joints } = skeleton;
  let best = 0;
  let bestDistance = Infinity;
  for (let k = 0; k < bones.length >> 1; k++) {
    const ax = joints[2 * bones[2 * k]];
    const ay = joints[2 * bones[2 * k] + 1];
    const ex = joints[2 * bones[2 * k + 1]] - ax;
    const ey = joints[2 * bones[2 * k + 1] + 1] - ay;
    const s = segmentParameter(x, y, ax, ay, ex, ey);
    const distance = Math.hypot(x - ax - s * ex, y - ay - s * ey);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = k;
    }
  }
  return best;
}
