import type { ChordalAxis, ClassifiedMesh, PickedPart, Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';
import { pickPart } from '../pick/pickPart.ts';
import { pickBonePart } from '../pick/pickBonePart.ts';
import { segmentParameter } from '../math/segmentParameter.ts';
import { segmentsIntersect } from '../math/segmentsIntersect.ts';

/**
 * Picks the part a click moves in a rig with cuts: the paper's rule, with the bone found by its axis path
 * as seen from the click, not through a slit.
 *
 * A cut part lies over the body, so a straight bone of the body can run right across it (the body's axis
 * bends round under a folded arm, and its chord crosses the arm): the paper's nearest-perpendicular rule would
 * pick the body from a click on the arm. Here the bone is the one whose axis path (`bonePaths`, the polyline
 * of axis vertices between its joints) comes nearest the click along a straight line that crosses no cut;
 * pivot = the bone's end farther from the click and the region are then exactly as in `pickPart` (§4 steps 3, 4).
 * Without cuts, or when no path is visible from the click, this is `pickPart` itself.
 * @param skeleton The skeleton (image pixels), with bone paths.
 * @param mesh The contour CDT it was built on (slits are contour edges there).
 * @param axis The chordal axis whose vertices the bone paths index.
 * @param cuts The cuts' centre lines (`Rig.cuts`), `[x0, y0, ...]` image pixels each.
 * @param x Click x in image pixels.
 * @param y Click y in image pixels.
 * @param loopCuts Loop cuts for a mesh with holes (`Rig.loopCuts`), as `pickPart` takes them.
 * @returns The picked part (`fallback` true when the click saw no bone path and `pickPart`'s fallback was taken).
 * @throws HoneError `NO_SKELETON` when the skeleton has no bone; `BAD_COORDINATES` when x or y is not finite.
 * @example const part = pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts, 125, 155);
 */
export function pickCutPart(
  skeleton: Skeleton,
  mesh: ClassifiedMesh,
  axis: ChordalAxis,
  cuts: readonly Float64Array[],
  x: number,
  y: number,
  loopCuts?: Uint32Array,
): PickedPart {
  const loop = loopCuts && loopCuts.length ? loopCuts : undefined;
  if (cuts.length === 0) return pickPart(skeleton, mesh, x, y, loop);
  if (!Number.isFinite(x) || !Number.isFinite(y)) throw new HoneError('BAD_COORDINATES', `click (${x}, ${y}) is not a finite point`);
  if (skeleton.bones.length < 2) throw new HoneError('NO_SKELETON', 'the skeleton has no bone to pick');
  const bone = nearestVisibleBone(skeleton, axis, cuts, x, y);
  if (bone < 0) return pickPart(skeleton, mesh, x, y, loop);
  return pickBonePart(skeleton, mesh, bone, x, y, false, loop);
}

/** The bone whose path (joint, axis vertices, joint) has the point nearest (x, y) seen without crossing a cut; -1 if none. */
function nearestVisibleBone(skeleton: Skeleton, axis: ChordalAxis, cuts: readonly Float64Array[], x: number, y: number): number {
  const { bones, joints, bonePaths, bonePathStarts } = skeleton;
  const candidates: { bone: number; distance: number; qx: number; qy: number }[] = [];
  for (let k = 0; k < bones.length >> 1; k++) {
    const path: number[] = [joints[2 * bones[2 * k]], joints[2 * bones[2 * k] + 1]];
    const start = bonePathStarts.length > k + 1 ? bonePathStarts[k] : 0;
    const end = bonePathStarts.length > k + 1 ? bonePathStarts[k + 1] : 0;
    for (let i = start; i < end; i++) path.push(axis.vertices[2 * bonePaths[i]], axis.vertices[2 * bonePaths[i] + 1]);
    path.push(joints[2 * bones[2 * k + 1]], joints[2 * bones[2 * k + 1] + 1]);
    for (let i = 2; i + 1 < path.length; i += 2) {
      const q = nearestOnSegment(x, y, path[i - 2], path[i - 1], path[i], path[i + 1]);
      candidates.push({ bone: k, distance: Math.hypot(q[0] - x, q[1] - y), qx: q[0], qy: q[1] });
    }
  }
  candidates.sort((p, q) => p.distance - q.distance || p.bone - q.bone);
  for (const c of candidates) if (!crossesCut(cuts, x, y, c.qx, c.qy)) return c.bone;
  return -1;
}

function nearestOnSegment(x: number, y: number, ax: number, ay: number, bx: number, by: number): [number, number] {
  const ex = bx - ax;
  const ey = by - ay;
  const s = segmentParameter(x, y, ax, ay, ex, ey);
  return [ax + s * ex, ay + s * ey];
}

/** True when the segment from (x0, y0) to (x1, y1) meets one of the cuts' centre lines. */
function crossesCut(cuts: readonly Float64Array[], x0: number, y0: number, x1: number, y1: number): boolean {
  for (const cut of cuts) {
    for (let i = 2; i + 1 < cut.length; i += 2) {
      if (segmentsIntersect(x0, y0, x1, y1, cut[i - 2], cut[i - 1], cut[i], cut[i + 1])) return true;
    }
  }
  return false;
}
