/** What the pointer is on in the posed character: the nearest joint, and the part a click would move. */
import { pickPart } from '../../../core/src/pick/pickPart.ts';
import { pickCutPart } from '../../../core/src/cuts/pickCutPart.ts';
import type { PickedPart } from '../../../core/src/types.ts';
import type { Deformation } from '../model/deformation.ts';
import { pickPieceAt } from '../model/pieces.ts';
import type { PosedPoints } from '../model/posePoints.ts';
import type { RigData } from '../model/types.ts';
import type { ImagePoint } from '../tools/ToolState.ts';

/**
 * The posed joint nearest to p within `radius` (image pixels), or null; with `movable`, only joints with a
 * bone to their parent in `hierarchy`. `joints` is `[x0, y0, ...]`, image pixels.
 */
export function jointNearOnPose(joints: Float64Array, hierarchy: Deformation['hierarchy'], p: ImagePoint, radius: number, movable: boolean): number | null {
  let best: number | null = null;
  let bestDistance = radius;
  for (let j = 0; j < joints.length >> 1; j++) {
    if (movable && hierarchy.jointBone[j] < 0) continue;
    const distance = Math.hypot(joints[2 * j] - p.x, joints[2 * j + 1] - p.y);
    if (distance <= bestDistance) {
      best = j;
      bestDistance = distance;
    }
  }
  return best;
}

/**
 * The part a click at p inside the character would move, picked on the posed skeleton `points`;
 * `hierarchy` is the pieces' (only read when the rig has several pieces).
 */
export function pickOnPose(rig: RigData, points: PosedPoints, hierarchy: Deformation['hierarchy'] | undefined, p: ImagePoint): PickedPart | null {
  if (rig.pieces) {
    // Several pieces: the paper's pick on the piece under the pointer, at its posed place.
    return pickPieceAt({ ...rig, pieces: rig.pieces }, points.vertices, points.joints, hierarchy, p.x, p.y);
  }
  // With cuts, at rest, the bone is found by its axis path as seen from the click (a cut part lies over the body).
  const atRest = rig.cuts?.length && points.joints.every((v, i) => Math.abs(v - rig.skeleton.joints[i]) < 1e-6);
  return atRest
    ? pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts!, p.x, p.y)
    : pickPart({ ...rig.skeleton, joints: points.joints }, { ...rig.mesh, vertices: points.vertices }, p.x, p.y);
}
