import type { Animation } from './Animation.ts';

/**
 * Every time at which some track has a key, sorted ascending, without repeats.
 * @example keyTimes(animation) // [0, 0.5, 1]
 */
export function keyTimes(animation: Animation): number[] {
  const all = new Set<number>();
  for (const track of animation.rotations) for (const key of track.keys) all.add(key.time);
  for (const key of animation.figure) all.add(key.time);
  for (const track of [...animation.ikTargets, ...animation.pins]) for (const key of track.keys) all.add(key.time);
  return [...all].sort((a, b) => a - b);
}
