import type { ChordalAxis, TriMesh } from '../types.ts';
import { JointKind } from '../types.ts';
import type { BonePoint } from './findBoneNear.ts';
import type { WorkingSkeleton } from './toWorkingSkeleton.ts';
import { triangleHolding } from './triangleHolding.ts';

/** A new joint must keep this fraction of the bone's length from either end (else the two bones would be slivers). */
const minGap = 0.05;

/**
 * Splits a bone at a point on it by a new bend joint, in place; the new joint gets the last id.
 *
 *   a ────────────── b        a ───── n ─────── b
 *   path p0 … pi … pm    →    p0 … pi   pi … pm
 *
 * Bone k keeps its id and now ends at n; the new bone (last id) runs from n to b. The axis path is cut at the
 * vertex nearest the point (`pathIndex`), which both halves share, as bones meeting at a bend joint must.
 * @param w The working skeleton (image pixels); changed only when the split is made.
 * @param axis The axis the bone paths run on (the new joint's width).
 * @param mesh The contour CDT (the new joint's triangle).
 * @param at The bone and the point on it, from `findBoneNear`.
 * @returns Null when done, else why not (too near an end of the bone, or the point is outside the character).
 * @example splitBone(w, rig.axis, rig.mesh, findBoneNear(w, rig.axis, 120, 80, reach)!)
 */
export function splitBone(w: WorkingSkeleton, axis: ChordalAxis, mesh: TriMesh, at: BonePoint): string | null {
  const k = at.bone;
  const a = w.bones[2 * k];
  const b = w.bones[2 * k + 1];
  const length = Math.hypot(w.joints[2 * b] - w.joints[2 * a], w.joints[2 * b + 1] - w.joints[2 * a + 1]);
  const fromA = Math.hypot(at.x - w.joints[2 * a], at.y - w.joints[2 * a + 1]);
  const fromB = Math.hypot(at.x - w.joints[2 * b], at.y - w.joints[2 * b + 1]);
  if (length === 0 || Math.min(fromA, fromB) < minGap * length) return `the point is too near joint ${fromA < fromB ? a : b} to split bone ${k} there`;
  const t = triangleHolding(mesh, at.x, at.y);
  if (t < 0) return `the point on bone ${k} is outside the character`;
  const n = w.kinds.length;
  const path = w.paths[k];
  const vertex = path[at.pathIndex];
  w.joints.push(at.x, at.y);
  w.kinds.push(JointKind.bend);
  w.triangles.push(t);
  w.widths.push(axis.vertexWidths[vertex] ?? 0);
  w.bones[2 * k + 1] = n;
  w.bones.push(n, b);
  w.paths[k] = path.slice(0, at.pathIndex + 1);
  w.paths.push(path.slice(at.pathIndex));
  return null;
}
