/**
 * Keyed IK targets and ARAP pins in the editor: the animation's pose at a time with both re-solved (core's
 * `solveKeyedIK`, `prepareKeyedPins`, `sculptKeyedPins`), and the IK/pin keys that "Set key" adds.
 * Coordinates are the picture's full-resolution pixels; angles radians, positive = clockwise on screen.
 */
import type { Animation, PointKey, PointTrack } from '../../../core/src/animate/Animation.ts';
import { sampleAnimation } from '../../../core/src/animate/sampleAnimation.ts';
import { solveKeyedIK } from '../../../core/src/animate/solveKeyedIK.ts';
import { prepareKeyedPins, type KeyedPins } from '../../../core/src/animate/prepareKeyedPins.ts';
import { sculptKeyedPins } from '../../../core/src/animate/sculptKeyedPins.ts';
import { poseSkeleton } from '../../../core/src/hierarchy/poseSkeleton.ts';
import { nearestVertex } from '../../../core/src/math/nearestVertex.ts';
import type { SkinWeights } from '../../../core/src/skin/computeSkinWeights.ts';
import type { DeformationMesh } from '../../../core/src/refine/refineMesh.ts';
import type { Deformation } from './deformation.ts';
import { posePoints, type FoldedPose, type PosedPoints } from './posePoints.ts';
import type { PoseEdit, RigData } from './types.ts';

/** Two times closer than this (seconds) are the same key (as in keys.ts). */
const sameTime = 1e-6;

const pinCache = new WeakMap<Animation, WeakMap<DeformationMesh, KeyedPins | null>>();

/** The animation's pins bound to the deformation mesh (cached per animation and mesh); null: none, or they cannot hold it. */
function keyedPinsOf(animation: Animation, mesh: DeformationMesh): KeyedPins | null {
  let table = pinCache.get(animation);
  if (!table) pinCache.set(animation, (table = new WeakMap()));
  let pins = table.get(mesh);
  if (pins === undefined) {
    try {
      pins = prepareKeyedPins(mesh, animation);
    } catch {
      pins = null; // e.g. a piece of the mesh with one pin only: ARAP cannot hold it, the bones alone pose it.
    }
    table.set(mesh, pins);
  }
  return pins;
}

/**
 * The animation's pose at `time` with everything keyed applied: rotations and figure sampled, IK chains
 * re-solved towards their interpolated targets (within `limits`), and the rest sculpted so the pins land on
 * their interpolated targets under `weights`.
 */
export function keyedPose(rig: RigData, d: Deformation, weights: SkinWeights, animation: Animation, time: number, limits?: Float64Array): FoldedPose {
  const sampled = sampleAnimation(animation, time);
  const root = animation.figure.length > 0 ? sampled.root : undefined;
  const fitting = limits && limits.length === 2 * d.hierarchy.boneHead.length ? limits : undefined;
  const angles = sampled.ikTargets.length > 0 ? solveKeyedIK(d.hierarchy, rig.skeleton.joints, sampled, fitting) : sampled.angles;
  const pins = animation.pins.length > 0 ? keyedPinsOf(animation, d.mesh) : null;
  if (!pins) return { angles, root, rest: d.mesh.vertices };
  const transforms = poseSkeleton(d.hierarchy, rig.skeleton.joints, root ? { angles, root } : { angles }).transforms;
  return { angles, root, rest: sculptKeyedPins(pins, sampled.pins, weights, transforms) };
}

/** What "Set key" needs to key IK targets and pins besides the angles. */
export interface TargetKeying {
  readonly rig: RigData;
  readonly d: Deformation;
  /** The pose edits about to be folded into the keys. */
  readonly edits: readonly PoseEdit[];
  /** The document's ARAP pins (deformation-mesh vertex ids). */
  readonly pins: Int32Array | undefined;
  /** The pose shown now (what the key is to hold). */
  readonly shown: PosedPoints;
  /** The pose the animation gave at another time, before this key (to key a new track's earlier keys with). */
  readonly poseAt: (time: number) => PosedPoints;
}

/**
 * `animation` (already holding the angles keyed at `time`) with IK targets and ARAP pins keyed there too:
 * - IK: every limb end dragged by an IK edit, and every one keyed before, gets a key at its shown place;
 * - pins: when an ARAP edit is folded in (or pins were keyed before), every pin, every dragged ARAP handle and
 *   every pin keyed before gets a key at its shown place, anchored at its vertex's rest position.
 * A track new at this key gets, at each earlier key time, the place the animation gave it there, so earlier keys
 * still show what they showed.
 */
export function keyTargets(animation: Animation, before: Animation | undefined, time: number, k: TargetKeying): Animation {
  const rest = k.d.mesh.vertices;
  const ikJoints = new Set(animation.ikTargets.map((t) => t.id));
  for (const e of k.edits) if (e.type === 'ik') ikJoints.add(e.endJoint);
  const arapEdited = k.edits.some((e) => e.type === 'arap');
  const pinVertices: number[] = [];
  if (arapEdited || animation.pins.length > 0) {
    for (const t of animation.pins) if (t.anchor) pinVertices.push(nearestVertex(rest, t.anchor[0], t.anchor[1]));
    for (const v of k.pins ?? []) pinVertices.push(v);
    for (const e of k.edits) if (e.type === 'arap' && e.handle !== undefined) pinVertices.push(e.handle);
  }
  const earlier = before ? keyTimesOf(before).filter((t) => Math.abs(t - time) > sameTime) : [];
  const earlierPoses = new Map<number, PosedPoints>();
  const at = (t: number) => {
    let p = earlierPoses.get(t);
    if (!p) earlierPoses.set(t, (p = k.poseAt(t)));
    return p;
  };
  const ikTargets = [...ikJoints].sort((a, b) => a - b).map((j) => {
    const old = animation.ikTargets.find((t) => t.id === j);
    const key = { time, x: k.shown.joints[2 * j], y: k.shown.joints[2 * j + 1] };
    return { id: j, keys: withKey(old?.keys, key, earlier, (t) => pointOf(at(t).joints, j)) };
  });
  const pins: PointTrack[] = [];
  const seen = new Set<number>();
  let nextId = animation.pins.reduce((m, t) => Math.max(m, t.id + 1), 0);
  for (const v of pinVertices) {
    if (v < 0 || v >= rest.length >> 1 || seen.has(v)) continue;
    seen.add(v);
    const old = animation.pins.find((t) => t.anchor && nearestVertex(rest, t.anchor[0], t.anchor[1]) === v);
    const key = { time, x: k.shown.deformed[2 * v], y: k.shown.deformed[2 * v + 1] };
    const keys = withKey(old?.keys, key, earlier, (t) => pointOf(at(t).deformed, v));
    pins.push({ id: old ? old.id : nextId++, anchor: old?.anchor ?? [rest[2 * v], rest[2 * v + 1]], keys });
  }
  return { ...animation, ikTargets, pins: pins.sort((a, b) => a.id - b.id) };
}

/** The posed points of the animation's keyed pose at `time` (for `TargetKeying.poseAt`). */
export function keyedPoints(rig: RigData, d: Deformation, weights: SkinWeights, animation: Animation, time: number, limits?: Float64Array): PosedPoints {
  return posePoints(rig, d, weights, keyedPose(rig, d, weights, animation, time, limits));
}

/** A track's keys with `key` set (a new track: also a key at each earlier time, at `earlierAt(t)`). */
function withKey(keys: readonly PointKey[] | undefined, key: { time: number; x: number; y: number }, earlier: number[], earlierAt: (t: number) => { x: number; y: number }): PointKey[] {
  const base: PointKey[] = keys ? keys.filter((q) => Math.abs(q.time - key.time) > sameTime) : earlier.map((t) => ({ time: t, ...earlierAt(t), easing: 'linear' }));
  const old = keys?.find((q) => Math.abs(q.time - key.time) <= sameTime);
  base.push({ ...key, easing: old ? old.easing : 'linear' });
  return base.sort((a, b) => a.time - b.time);
}

function keyTimesOf(a: Animation): number[] {
  const times = [...a.rotations.flatMap((t) => t.keys.map((q) => q.time)), ...a.figure.map((q) => q.time), ...a.ikTargets.flatMap((t) => t.keys.map((q) => q.time)), ...a.pins.flatMap((t) => t.keys.map((q) => q.time))].sort((x, y) => x - y);
  return times.filter((t, i) => i === 0 || t - times[i - 1] > sameTime);
}

function pointOf(points: Float64Array, i: number): { x: number; y: number } {
  return { x: points[2 * i], y: points[2 * i + 1] };
}
