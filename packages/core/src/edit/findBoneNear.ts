import type { ChordalAxis } from '../types.ts';
import type { EditReach } from './findJointNear.ts';
import type { WorkingSkeleton } from './toWorkingSkeleton.ts';

/** A point on a bone: the bone, the foot of the perpendicular (image pixels), and the nearest vertex of its axis path. */
export interface BonePoint {
  readonly bone: number;
  readonly x: number;
  readonly y: number;
  /** Index into the bone's path (`w.paths[bone]`) of the axis vertex nearest the foot. */
  readonly pathIndex: number;
}

/**
 * The bone nearest (x, y) by point-segment distance, when (x, y) is within reach of it (`max(minReach, reach ×
 * width)`, the width of the shape at the bone's axis vertex nearest the foot), else null.
 * @param w The working skeleton (image pixels).
 * @param axis The axis the bone paths run on.
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @param reach How near counts.
 * @returns The bone and the foot of the perpendicular, or null.
 * @example findBoneNear(w, rig.axis, 120, 80, { reach: 0.5, minReach: 2 })
 */
export function findBoneNear(w: WorkingSkeleton, axis: ChordalAxis, x: number, y: number, reach: EditReach): BonePoint | null {
  let best = -1;
  let bestDistance = Infinity;
  let bestS = 0;
  for (let k = 0; k < w.bones.length >> 1; k++) {
    const s = footParameter(w, k, x, y);
    const [fx, fy] = along(w, k, s);
    const distance = Math.hypot(fx - x, fy - y);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = k;
      bestS = s;
    }
  }
  if (best < 0) return null;
  const [fx, fy] = along(w, best, bestS);
  const path = w.paths[best];
  let pathIndex = 0;
  let nearest = Infinity;
  for (let i = 0; i < path.length; i++) {
    const d = Math.hypot(axis.vertices[2 * path[i]] - fx, axis.vertices[2 * path[i] + 1] - fy);
    if (d < nearest) {
      nearest = d;
      pathIndex = i;
    }
  }
  const width = axis.vertexWidths[path[pathIndex]] ?? 0;
  if (bestDistance > Math.max(reach.minReach, reach.reach * width)) return null;
  return { bone: best, x: fx, y: fy, pathIndex };
}

/** Where along bone k (0 at its first joint, 1 at its second) the perpendicular from (x, y) falls, clamped. */
function footParameter(w: WorkingSkeleton, k: number, x: number, y: number): number {
  const a = w.bones[2 * k];
  const b = w.bones[2 * k + 1];
  const ex = w.joints[2 * b] - w.joints[2 * a];
  const ey = w.joints[2 * b + 1] - w.joints[2 * a + 1];
  const lengthSquared = ex * ex + ey * ey;
  if (lengthSquared === 0) return 0;
  return Math.min(1, Math.max(0, ((x - w.joints[2 * a]) * ex + (y - w.joints[2 * a + 1]) * ey) / lengthSquared));
}

function along(w: WorkingSkeleton, k: number, s: number): [number, number] {
  const a = w.bones[2 * k];
  const b = w.bones[2 * k + 1];
  return [
    w.joints[2 * a] + s * (w.joints[2 * b] - w.joints[2 * a]),
    w.joints[2 * a + 1] + s * (w.joints[2 * b + 1] - w.joints[2 * a + 1]),
  ];
}
