/**
 * The timeline's edits on core's `Animation`, as pure functions: each returns a new animation.
 * Times are seconds, angles radians (positive = clockwise on screen), points image pixels.
 */
import type { Animation, AngleKey, Easing, FigureKey, RotationTrack } from '../../../core/src/animate/Animation.ts';
import { sampleAnimation } from '../../../core/src/animate/sampleAnimation.ts';

/** A selected key: the keys at `time` of one bone (`bone`), or of every track (`bone` null: the summary row). */
export interface KeySelection {
  readonly time: number;
  readonly bone: number | null;
}

/** Two times closer than this (seconds) are the same key. */
const sameTime = 1e-6;
/** Angles closer than this (radians) are the same pose. */
const sameAngle = 1e-9;

/** A new empty animation: 2 s at 24 fps, looping; the figure turns about `pivot` (image pixels). */
export function emptyAnimation(boneCount: number, pivot: readonly [number, number]): Animation {
  return { name: 'animation', duration: 2, fps: 24, loop: true, boneCount, rotations: [], figure: [], figurePivot: [pivot[0], pivot[1]], ikTargets: [], pins: [] };
}

/** The last time a user can stand on: the duration, or for a loop its last frame (the duration plays as time 0). */
export function lastTime(animation: Pick<Animation, 'fps' | 'duration' | 'loop'>): number {
  return animation.loop ? Math.max(0, animation.duration - 1 / animation.fps) : animation.duration;
}

/** `time` moved onto the animation's frame grid and into [0, lastTime]. */
export function snapTime(animation: Pick<Animation, 'fps' | 'duration' | 'loop'>, time: number): number {
  const t = Math.round(time * animation.fps) / animation.fps;
  return Math.min(lastTime(animation), Math.max(0, Number.isFinite(t) ? t : 0));
}

/** The 6-number figure affine as a turn about `pivot` then an offset (the inverse of core's `figureTransform`). */
export function figureKeyOf(root: Float64Array, pivot: readonly [number, number], time: number, easing: Easing): FigureKey {
  const [px, py] = pivot;
  const cos = root[0], sin = root[1];
  const angle = Math.atan2(sin, cos);
  return { time, angle, x: root[4] - px + (cos * px - sin * py), y: root[5] - py + (sin * px + cos * py), easing };
}

function isIdentity(root: Float64Array | undefined): boolean {
  if (!root) return true;
  return Math.abs(root[0] - 1) < 1e-9 && Math.abs(root[1]) < 1e-9 && Math.abs(root[2]) < 1e-9 && Math.abs(root[3] - 1) < 1e-9 && Math.abs(root[4]) < 1e-6 && Math.abs(root[5]) < 1e-6;
}

/** Inserts or replaces the key at `key.time` in keys sorted by time (keeps the old key's easing when replacing). */
function upsert<K extends { time: number; easing: Easing }>(keys: readonly K[], key: K): K[] {
  const out = keys.filter((k) => Math.abs(k.time - key.time) > sameTime);
  const old = keys.find((k) => Math.abs(k.time - key.time) <= sameTime);
  out.push(old ? { ...key, easing: old.easing } : key);
  return out.sort((a, b) => a.time - b.time);
}

/**
 * Keys a pose at `time`: every bone that already has a track, and every bone whose angle differs from what the
 * animation gives there, gets a key with its angle (so the pose at `time` is exactly `angles`); the figure too
 * when it is animated or moved.
 * @param angles Local angle per bone, radians (`animation.boneCount` entries).
 * @param root The figure's affine (6 numbers), or undefined for none.
 */
export function setKeys(animation: Animation, time: number, angles: Float64Array, root: Float64Array | undefined): Animation {
  const now = sampleAnimation(animation, time);
  const tracks = new Map(animation.rotations.map((t) => [t.bone, t.keys]));
  // A bone keyed for the first time keeps, at the keys set before, the angle it had there: each key is the pose it keyed.
  const earlier = allKeyTimes(animation).filter((t) => Math.abs(t - time) > sameTime).map((t) => ({ time: t, pose: sampleAnimation(animation, t).angles }));
  for (let b = 0; b < animation.boneCount; b++) {
    const keyed = tracks.get(b);
    if (!keyed && Math.abs(angles[b] - now.angles[b]) < sameAngle) continue;
    const base: AngleKey[] = keyed ? [...keyed] : earlier.map((k) => ({ time: k.time, angle: k.pose[b], easing: 'linear' }));
    tracks.set(b, upsert<AngleKey>(base, { time, angle: angles[b], easing: 'linear' }));
  }
  const rotations: RotationTrack[] = [...tracks].sort((a, b) => a[0] - b[0]).map(([bone, keys]) => ({ bone, keys }));
  const figure = animation.figure.length > 0 || !isIdentity(root)
    ? upsert(animation.figure, figureKeyOf(root ?? new Float64Array([1, 0, 0, 1, 0, 0]), animation.figurePivot, time, 'linear'))
    : animation.figure;
  return { ...animation, rotations, figure };
}

/** Whether a key lies at `selection` (one bone's, or any track's for the summary row). */
export function hasKey(animation: Animation, selection: KeySelection): boolean {
  const at = (k: { time: number }) => Math.abs(k.time - selection.time) <= sameTime;
  if (selection.bone !== null) return animation.rotations.some((t) => t.bone === selection.bone && t.keys.some(at));
  return animation.rotations.some((t) => t.keys.some(at)) || animation.figure.some(at) || [...animation.ikTargets, ...animation.pins].some((t) => t.keys.some(at));
}

/** Removes the selected keys (tracks left empty are dropped). */
export function deleteKeys(animation: Animation, selection: KeySelection): Animation {
  const keep = (k: { time: number }) => Math.abs(k.time - selection.time) > sameTime;
  const rotations = animation.rotations
    .map((t) => (selection.bone === null || t.bone === selection.bone ? { bone: t.bone, keys: t.keys.filter(keep) } : t))
    .filter((t) => t.keys.length > 0);
  const figure = selection.bone === null ? animation.figure.filter(keep) : animation.figure;
  // The summary row also takes the IK targets' and pins' keys at that time (tracks left empty are dropped).
  const points = (tracks: Animation['pins']) => (selection.bone === null ? tracks.map((t) => ({ ...t, keys: t.keys.filter(keep) })).filter((t) => t.keys.length > 0) : tracks);
  return { ...animation, rotations, figure, ikTargets: points(animation.ikTargets), pins: points(animation.pins) };
}

/** Sets the easing of the selected keys (the way from them to the next key). */
export function setEasing(animation: Animation, selection: KeySelection, easing: Easing): Animation {
  const ease = <K extends { time: number; easing: Easing }>(k: K): K => (Math.abs(k.time - selection.time) <= sameTime ? { ...k, easing } : k);
  const rotations = animation.rotations.map((t) => (selection.bone === null || t.bone === selection.bone ? { bone: t.bone, keys: t.keys.map(ease) } : t));
  const figure = selection.bone === null ? animation.figure.map(ease) : animation.figure;
  const points = (tracks: Animation['pins']) => (selection.bone === null ? tracks.map((t) => ({ ...t, keys: t.keys.map(ease) })) : tracks);
  return { ...animation, rotations, figure, ikTargets: points(animation.ikTargets), pins: points(animation.pins) };
}

/** The easing of the selected keys (the first found), or null when there is no key there. */
export function easingAt(animation: Animation, selection: KeySelection): Easing | null {
  const at = (k: { time: number }) => Math.abs(k.time - selection.time) <= sameTime;
  for (const t of animation.rotations) {
    if (selection.bone !== null && t.bone !== selection.bone) continue;
    const k = t.keys.find(at);
    if (k) return k.easing;
  }
  const f = selection.bone === null ? animation.figure.find(at) : undefined;
  return f ? f.easing : null;
}

/** Every key time of the animation (rotations and figure), ascending, without repeats. */
export function allKeyTimes(animation: Animation): number[] {
  const points = [...animation.ikTargets, ...animation.pins].flatMap((t) => t.keys.map((k) => k.time));
  const times = [...animation.rotations.flatMap((t) => t.keys.map((k) => k.time)), ...animation.figure.map((k) => k.time), ...points].sort((a, b) => a - b);
  return times.filter((t, i) => i === 0 || t - times[i - 1] > sameTime);
}

/** Whether the animation has any key at all. */
export function hasAnyKey(animation: Animation | undefined): animation is Animation {
  return !!animation && (animation.rotations.some((t) => t.keys.length > 0) || animation.figure.length > 0 || [...animation.ikTargets, ...animation.pins].some((t) => t.keys.length > 0));
}
