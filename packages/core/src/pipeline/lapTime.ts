import type { RigTimings } from './buildRig.ts';

/** The current time in milliseconds (`performance.now()`, which both the browser and Node have). */
export function now(): number {
  return globalThis.performance.now();
}

/**
 * Ends a pipeline stage: records its duration in `timings` (when given) and returns the time the next stage starts.
 * @param timings Filled in place, milliseconds per stage; undefined: nothing is recorded.
 * @param stage The stage that ends.
 * @param start When it started (`now()`), milliseconds.
 * @returns `now()`.
 * @example t = lapTime(timings, 'mask', t)
 */
export function lapTime(timings: RigTimings | undefined, stage: keyof RigTimings, start: number): number {
  const end = now();
  if (timings) timings[stage] = end - start;
  return end;
}
