import type { Animation } from './Animation.ts';

/**
 * The times, in seconds, at which an animation's frames are rendered or exported.
 * A looping animation gets `round(duration · fps)` frames at `i / fps` (the last frame is not a copy of the
 * first, so the loop does not stutter); a one-shot animation gets one more, ending exactly at `duration`.
 * At least 1 frame; at most `maxFrames` (default 10,000).
 * @example frameTimes({ ...wave, duration: 1, fps: 4, loop: true }) // [0, 0.25, 0.5, 0.75]
 */
export function frameTimes(animation: Pick<Animation, 'duration' | 'fps' | 'loop'>, maxFrames = 10_000): number[] {
  const { duration, fps, loop } = animation;
  const intervals = Math.max(1, Math.min(maxFrames, Math.round(duration * fps)));
  const count = loop ? intervals : Math.min(maxFrames, intervals + 1);
  const times: number[] = [];
  for (let i = 0; i < count; i++) times.push(loop ? i / fps : count === 1 ? 0 : (i * duration) / (count - 1));
  return times;
}
