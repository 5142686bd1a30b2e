import type { WorkingSkeleton } from './toWorkingSkeleton.ts';

/** How far from a joint or bone an edit's point may be, as a fraction of the local width, and at least `minReach` pixels. */
export interface EditReach {
  /** Fraction of the local width of the shape. Default 0.5. */
  readonly reach: number;
  /** Smallest reach in image pixels. Default 2. */
  readonly minReach: number;
}

/**
 * The joint nearest (x, y) among those within their reach of it (`max(minReach, reach × width)`), or -1: the
 * same joint at another detail level sits about where it was, within a fraction of the limb's width.
 * @param w The working skeleton (image pixels).
 * @param x Point x in image pixels.
 * @param y Point y in image pixels.
 * @param reach How near counts.
 * @returns A joint id, or -1.
 * @example findJointNear(w, 120, 80, { reach: 0.5, minReach: 2 })
 */
export function findJointNear(w: WorkingSkeleton, x: number, y: number, reach: EditReach): number {
  let best = -1;
  let bestDistance = Infinity;
  for (let j = 0; j < w.kinds.length; j++) {
    const distance = Math.hypot(w.joints[2 * j] - x, w.joints[2 * j + 1] - y);
    if (distance > Math.max(reach.minReach, reach.reach * w.widths[j])) continue;
    if (distance < bestDistance) {
      bestDistance = distance;
      best = j;
    }
  }
  return best;
}
