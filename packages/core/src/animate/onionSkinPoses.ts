import type { Animation, Pose } from './Animation.ts';
import { sampleAnimation } from './sampleAnimation.ts';
import { keyTimes } from './keyTimes.ts';

/** The keyed poses either side of a time, for drawing an onion skin. */
export interface OnionSkin {
  /** Time of the nearest key strictly before, or undefined. */
  readonly previousTime?: number;
  /** The pose there. */
  readonly previous?: Pose;
  /** Time of the nearest key strictly after, or undefined. */
  readonly nextTime?: number;
  readonly next?: Pose;
}

/**
 * The poses at the keys just before and just after `time`: sampling the animation at key times (over all
 * tracks: rotations, figure, IK targets, pins), which is all an onion skin needs.
 * @param animation The animation.
 * @param time Seconds, on the timeline (not wrapped).
 * @returns The previous and next keyed poses; either is absent when no key lies on that side.
 * @example const { previous, next } = onionSkinPoses(animation, 0.5)
 */
export function onionSkinPoses(animation: Animation, time: number): OnionSkin {
  const times = keyTimes(animation);
  let previousTime: number | undefined;
  let nextTime: number | undefined;
  for (const t of times) {
    if (t < time) previousTime = t;
    else if (t > time && nextTime === undefined) nextTime = t;
  }
  return {
    ...(previousTime !== undefined ? { previousTime, previous: sampleAnimation(animation, previousTime) } : {}),
    ...(nextTime !== undefined ? { nextTime, next: sampleAnimation(animation, nextTime) } : {}),
  };
}
