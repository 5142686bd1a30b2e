import type { Animation, AngleKey, Easing, FigureKey, Pose, PointKey, PointTarget, PointTrack } from './Animation.ts';
import { applyEasing } from './applyEasing.ts';
import { wrapAngle } from './wrapAngle.ts';

/**
 * Samples an animation at a time: the pose of every bone, the whole figure, IK and pin targets.
 *
 * Time wraps modulo `duration` when `loop` is set, else is clamped to [0, duration]. Before a track's first
 * key its value is the first key's, after the last key the last key's. Between two keys the value moves
 * by the first key's easing; rotations take the SHORT way round (350° → 10° passes through 0°, a turn of
 * +20°, never through 180°), so a key never spins a limb by more than half a turn: key in between for more.
 * @param animation The animation (plain data, see `Animation`).
 * @param time Seconds.
 * @returns A new pose (angles has `animation.boneCount` entries; bones without a track are 0).
 * @example const pose = sampleAnimation(wave, 0.25); poseSkeleton(hierarchy, rig.skeleton.joints, pose)
 */
export function sampleAnimation(animation: Animation, time: number): Pose {
  const t = localTime(animation, time);
  const angles = new Float64Array(animation.boneCount);
  for (const track of animation.rotations) {
    if (track.bone >= 0 && track.bone < angles.length) angles[track.bone] = sampleAngle(track.keys, t);
  }
  return {
    angles,
    root: figureTransform(animation, t),
    ikTargets: samplePoints(animation.ikTargets, t),
    pins: samplePoints(animation.pins, t),
  };
}

/** The time inside [0, duration] that `time` plays at. */
function localTime(animation: Animation, time: number): number {
  const d = animation.duration;
  if (!(d > 0) || !Number.isFinite(time)) return 0;
  if (animation.loop) return time - d * Math.floor(time / d);
  return time < 0 ? 0 : time > d ? d : time;
}

/** The segment of `keys` holding `t`: index of its first key and eased progress; -1 when there are no keys. */
function segment(keys: readonly { time: number; easing: Easing }[], t: number): { index: number; eased: number } {
  if (keys.length === 0) return { index: -1, eased: 0 };
  if (t <= keys[0].time) return { index: 0, eased: 0 };
  const last = keys.length - 1;
  if (t >= keys[last].time) return { index: last, eased: 0 };
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (keys[mid].time <= t) lo = mid;
    else hi = mid;
  }
  const span = keys[lo + 1].time - keys[lo].time;
  return { index: lo, eased: span > 0 ? applyEasing(keys[lo].easing, (t - keys[lo].time) / span) : 1 };
}

function sampleAngle(keys: readonly AngleKey[], t: number): number {
  const { index, eased } = segment(keys, t);
  if (index < 0) return 0;
  const a = keys[index].angle;
  if (eased === 0 || index === keys.length - 1) return a;
  return a + wrapAngle(keys[index + 1].angle - a) * eased;
}

function samplePoint(keys: readonly PointKey[], t: number): [number, number] {
  const { index, eased } = segment(keys, t);
  if (index < 0) return [0, 0];
  const k = keys[index];
  if (eased === 0 || index === keys.length - 1) return [k.x, k.y];
  const n = keys[index + 1];
  return [k.x + (n.x - k.x) * eased, k.y + (n.y - k.y) * eased];
}

function samplePoints(tracks: readonly PointTrack[], t: number): PointTarget[] {
  return tracks.filter((track) => track.keys.length > 0).map((track) => {
    const [x, y] = samplePoint(track.keys, t);
    return { id: track.id, x, y };
  });
}

/** T(offset) ∘ R(pivot, angle) in canvas `setTransform` layout. */
function figureTransform(animation: Animation, t: number): Float64Array {
  const keys: readonly FigureKey[] = animation.figure;
  const { index, eased } = segment(keys, t);
  if (index < 0) return new Float64Array([1, 0, 0, 1, 0, 0]);
  const k = keys[index];
  const n = index === keys.length - 1 || eased === 0 ? k : keys[index + 1];
  const angle = k.angle + wrapAngle(n.angle - k.angle) * eased;
  const ox = k.x + (n.x - k.x) * eased;
  const oy = k.y + (n.y - k.y) * eased;
  const [px, py] = animation.figurePivot;
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  // x' = M (x − p) + p + o with M = [cos −sin; sin cos] (clockwise on screen for angle > 0, y down).
  return new Float64Array([cos, sin, -sin, cos, px - (cos * px - sin * py) + ox, py - (sin * px + cos * py) + oy]);
}
