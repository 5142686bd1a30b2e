import type { Easing } from './Animation.ts';

/**
 * Maps a segment's linear progress u in [0, 1] to eased progress in [0, 1].
 * Cubic curves: ease-in u³, ease-out 1 − (1 − u)³, ease-in-out the cubic smoothstep 3u² − 2u³ (zero
 * speed at both keys, so a back-and-forth between two keys looks like a sine); step holds 0 until the end.
 * @param easing The key's easing.
 * @param u Progress through the segment, clamped to [0, 1].
 * @returns Eased progress; `applyEasing(e, 0) = 0` and `applyEasing(e, 1) = 1` for every easing but `step` (0 below 1).
 * @example applyEasing('ease-in-out', 0.5) // 0.5
 */
export function applyEasing(easing: Easing, u: number): number {
  const t = u <= 0 ? 0 : u >= 1 ? 1 : u;
  switch (easing) {
    case 'linear':
      return t;
    case 'ease-in':
      return t * t * t;
    case 'ease-out':
      return 1 - (1 - t) ** 3;
    case 'ease-in-out':
      return t * t * (3 - 2 * t);
    case 'step':
      return t >= 1 ? 1 : 0;
  }
}
