// Test-only: the rigs the edit tests replay on, built once per detail level, and small lookups on them.
import { buildRig, type Rig } from '../../src/pipeline/buildRig.ts';
import { paintStickFigure } from '../helpers/paintShapes.ts';
import { drawingPath, loadPicture } from '../helpers/loadPicture.ts';
import type { Skeleton } from '../../src/types.ts';

const cache = new Map<string, Rig>();

/** The painted stick figure (400 × 400: head, body, arms out to the sides, legs) at a detail level. */
export function stickRig(detail: number): Rig {
  const key = `stick ${detail}`;
  let rig = cache.get(key);
  if (!rig) cache.set(key, (rig = buildRig(paintStickFigure().picture, { detail })));
  return rig;
}

/** The shared drawing char1 at a detail level. */
export async function drawingRig(detail: number): Promise<Rig> {
  const key = `char1 ${detail}`;
  let rig = cache.get(key);
  if (!rig) cache.set(key, (rig = buildRig(await loadPicture(drawingPath('char1', 'texture.png')), { detail })));
  return rig;
}

/** The joint nearest (x, y). */
export function jointNearest(s: Skeleton, x: number, y: number): number {
  let best = -1;
  let bestDistance = Infinity;
  for (let j = 0; j < s.jointKinds.length; j++) {
    const d = Math.hypot(s.joints[2 * j] - x, s.joints[2 * j + 1] - y);
    if (d < bestDistance) {
      bestDistance = d;
      best = j;
    }
  }
  return best;
}

/** Joint j's position. */
export function jointAt(s: Skeleton, j: number): [number, number] {
  return [s.joints[2 * j], s.joints[2 * j + 1]];
}

/** Number of bones at joint j. */
export function degreeOf(s: Skeleton, j: number): number {
  return Array.from(s.bones).filter((b) => b === j).length;
}

/** The bone joining joints a and b, or -1. */
export function boneBetween(s: Skeleton, a: number, b: number): number {
  for (let k = 0; k < s.bones.length >> 1; k++) {
    if ((s.bones[2 * k] === a && s.bones[2 * k + 1] === b) || (s.bones[2 * k] === b && s.bones[2 * k + 1] === a)) return k;
  }
  return -1;
}

/** Bone k's axis path. */
export function pathOf(s: Skeleton, k: number): number[] {
  return Array.from(s.bonePaths.subarray(s.bonePathStarts[k], s.bonePathStarts[k + 1]));
}
