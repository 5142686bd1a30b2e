import type { Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import type { Animation, AngleKey, Easing, FigureKey, RotationTrack } from './Animation.ts';
import { findLimbRoles, type Limb, type LimbRole, type LimbRoles } from './findLimbRoles.ts';
import { wrapAngle } from './wrapAngle.ts';

/** The motion presets. */
export type MotionName = 'wave' | 'walk' | 'jump' | 'sway';

/** Every preset, in menu order. */
export const motionNames: readonly MotionName[] = ['wave', 'walk', 'jump', 'sway'];

/** Options of {@link createMotion}, merged over each preset's defaults. */
export interface MotionOptions {
  /** Seconds (> 0). Defaults: wave 2, walk 1, jump 1.2, sway 2. Cycles are fitted to it. */
  readonly duration?: number;
  /** Frames per second (> 0). Default 24. */
  readonly fps?: number;
}

/** What a preset did instead when the character lacks a limb it wants. */
export interface Substitution {
  /** The missing role. */
  readonly role: LimbRole;
  /** What the preset does instead, in words, e.g. `the body sways instead of waving`. */
  readonly instead: string;
}

/** A preset applied to one character. */
export interface Motion {
  readonly animation: Animation;
  /** The limbs found, from `findLimbRoles`. */
  readonly roles: LimbRoles;
  /** Empty when every role the preset wants was found. */
  readonly substituted: readonly Substitution[];
}

const DEG = Math.PI / 180;

/**
 * Applies a motion preset to the automatic skeleton of any character: finds its limbs by role
 * (`findLimbRoles`) and keys them.
 * - `wave`: the picture-right arm (else the left): its upper arm goes out sideways (turned by at most 30°,
 *   since its pivot may lie deep in the body), its last bone (forearm and hand) points up and swings ±25°
 *   about the elbow, twice a second (a one-bone arm is raised towards 60° and swings ±20°); the head tilts. No arm: the body sways
 *   instead (`substituted: arms`).
 * - `walk`: legs swing ±20° in opposite phase (knees counter-bend), arms swing against their leg, the body
 *   bobs twice per stride. No legs: the body bobs and waddles instead (`substituted: legs`).
 * - `jump`: crouch, leap (a quarter of the character's height), arms up and legs apart in the air, land
 *   and settle; one shot, not looping. No legs or arms: only the whole figure jumps (reported).
 * - `sway`: the whole figure rocks ±5° about the point between its feet, head and arms following a beat
 *   later. Needs no role.
 * Missing head: the head's part of a motion is left out (reported).
 * @param name The preset.
 * @param skeleton The skeleton (image pixels, origin top-left, y down).
 * @param hierarchy From `buildBoneHierarchy` on it.
 * @param options Duration and frame rate.
 * @returns The animation (over `hierarchy`'s bones), the roles found and any substitutions.
 * @throws HoneError `BAD_ARGUMENT` for an unknown preset or a duration or fps that is not > 0.
 * @example const { animation, substituted } = createMotion('wave', rig.skeleton, buildBoneHierarchy(rig.skeleton));
 */
export function createMotion(name: MotionName, skeleton: Skeleton, hierarchy: BoneHierarchy, options: MotionOptions = {}): Motion {
  if (!motionNames.includes(name)) throw new HoneError('BAD_ARGUMENT', `unknown motion "${name}" (one of ${motionNames.join(', ')})`);
  const duration = options.duration ?? defaultDurations[name];
  const fps = options.fps ?? 24;
  if (!(duration > 0) || !Number.isFinite(duration)) throw new HoneError('BAD_ARGUMENT', `duration ${duration} is not a positive number of seconds`);
  if (!(fps > 0) || !Number.isFinite(fps)) throw new HoneError('BAD_ARGUMENT', `fps ${fps} is not a positive number`);
  const roles = findLimbRoles(skeleton, hierarchy);
  const scene = makeScene(skeleton, hierarchy, roles, duration);
  const substituted: Substitution[] = [];
  let tracks: Tracks;
  if (name === 'wave') tracks = roles.arms.length > 0 ? wave(scene) : substitute(substituted, 'arms', 'the body sways instead of waving', sway(scene));
  else if (name === 'walk') tracks = roles.legs.length > 0 ? walk(scene) : substitute(substituted, 'legs', 'the body bobs and waddles instead of walking', waddle(scene));
  else if (name === 'jump') tracks = jump(scene, substituted);
  else tracks = sway(scene);
  if (!roles.head && name !== 'jump') substituted.push({ role: 'head', instead: 'no head found: the head does not move' });
  const animation: Animation = {
    name,
    duration,
    fps,
    loop: name !== 'jump',
    boneCount: hierarchy.boneHead.length,
    rotations: mergeTracks(tracks.rotations),
    figure: tracks.figure,
    figurePivot: scene.pivot,
    ikTargets: [],
    pins: [],
  };
  return { animation, roles, substituted };
}

const defaultDurations: Record<MotionName, number> = { wave: 2, walk: 1, jump: 1.2, sway: 2 };

interface Scene {
  readonly roles: LimbRoles;
  readonly duration: number;
  /** Height of the skeleton in pixels: motion sizes scale with it. */
  readonly height: number;
  readonly pivot: readonly [number, number];
  /** Rest direction of a bone, head to tail, radians (`atan2` in image pixels, y down). */
  readonly boneDirection: (bone: number) => number;
}

interface Tracks {
  readonly rotations: RotationTrack[];
  readonly figure: FigureKey[];
}

function makeScene(skeleton: Skeleton, hierarchy: BoneHierarchy, roles: LimbRoles, duration: number): Scene {
  const { joints } = skeleton;
  let top = Infinity;
  let bottom = -Infinity;
  for (let j = 0; j < joints.length >> 1; j++) {
    top = Math.min(top, joints[2 * j + 1]);
    bottom = Math.max(bottom, joints[2 * j + 1]);
  }
  const boneDirection = (k: number) => {
    const h = hierarchy.boneHead[k];
    const t = hierarchy.boneTail[k];
    return Math.atan2(joints[2 * t + 1] - joints[2 * h + 1], joints[2 * t] - joints[2 * h]);
  };
  return { roles, duration, height: Math.max(1, bottom - top), pivot: [joints[2 * hierarchy.root], bottom], boneDirection };
}

function substitute(list: Substitution[], role: LimbRole, instead: string, tracks: Tracks): Tracks {
  list.push({ role, instead });
  return tracks;
}

/**
 * Keys of `centre + amplitude · s(t)` where s runs 0, 1, 0, −1 at quarter periods (starting `phase`
 * quarters in): ease-out from a crossing to a peak, ease-in back, so the speed is continuous and zero at
 * the peaks, like a sine. `cycles` whole periods fill `duration`, so a loop closes without a jump.
 */
function oscillate(centre: number, amplitude: number, cycles: number, phase: number, duration: number): { time: number; value: number; easing: Easing }[] {
  const shape = [0, 1, 0, -1];
  const quarters = 4 * cycles;
  const keys = [];
  for (let q = 0; q <= quarters; q++) {
    const s = shape[(q + phase) % 4];
    keys.push({ time: (q * duration) / quarters, value: centre + amplitude * s, easing: (s === 0 ? 'ease-out' : 'ease-in') as Easing });
  }
  return keys;
}

function angleTrack(bone: number, keys: { time: number; value: number; easing: Easing }[]): RotationTrack {
  return { bone, keys: keys.map((k): AngleKey => ({ time: k.time, angle: k.value, easing: k.easing })) };
}

/** Local turn that points `limb` (base → end) in `direction` (radians, y down), times `fraction`. */
function toward(limb: Limb, direction: number, fraction = 1): number {
  return fraction * wrapAngle(direction - limb.direction);
}

/** Picture-left limbs turn one way, picture-right the other, so "outward" is the same on both sides. */
function outward(limb: Limb): number {
  return limb.side === 'left' ? 1 : -1;
}

function wave({ roles, duration, boneDirection }: Scene): Tracks {
  const arm = roles.arms.find((a) => a.side === 'right') ?? roles.arms[0];
  const side = arm.side === 'right' ? 1 : -1;
  const cycles = Math.max(1, Math.round(2 * duration));
  const rotations: RotationTrack[] = [];
  // A wave: the upper arm out sideways (20° above horizontal, turned by at most 30°: its pivot may lie deep
  // in the body), the last bone (forearm and hand) pointing up and swinging about the elbow.
  const upper = arm.bones[0];
  const lift = clamp(wrapAngle((side > 0 ? -20 : -160) * DEG - boneDirection(upper)), 30 * DEG);
  if (arm.bones.length >= 2) {
    const fore = arm.bones[arm.bones.length - 1];
    const up = wrapAngle((side > 0 ? -80 : -100) * DEG - (boneDirection(fore) + lift));
    rotations.push(angleTrack(upper, oscillate(lift, 4 * DEG, cycles, 1, duration)));
    rotations.push(angleTrack(fore, oscillate(up, 25 * DEG, cycles, 0, duration)));
  } else {
    const raised = clamp(toward(arm, (side > 0 ? -60 : -120) * DEG), 90 * DEG);
    rotations.push(angleTrack(upper, oscillate(raised, 20 * DEG, cycles, 0, duration)));
  }
  if (roles.head) rotations.push(angleTrack(roles.head.bones[0], oscillate(0, 4 * DEG, Math.max(1, Math.round(duration / 2)), 0, duration)));
  return { rotations, figure: [] };
}

function clamp(angle: number, limit: number): number {
  return Math.max(-limit, Math.min(limit, angle));
}

function walk(scene: Scene): Tracks {
  const { roles, duration, height } = scene;
  const rotations: RotationTrack[] = [];
  roles.legs.forEach((leg, i) => {
    const phase = i % 2 === 0 ? 0 : 2;
    rotations.push(angleTrack(leg.bones[0], oscillate(0, 20 * DEG, 1, phase, duration)));
    if (leg.bones.length >= 2) rotations.push(angleTrack(leg.bones[1], oscillate(0, -12 * DEG, 1, phase, duration)));
  });
  roles.arms.forEach((arm) => {
    // An arm swings against the leg on its side.
    const legIndex = roles.legs.findIndex((l) => l.side === arm.side);
    const phase = legIndex < 0 || legIndex % 2 === 0 ? 2 : 0;
    rotations.push(angleTrack(arm.bones[0], oscillate(0, 14 * DEG, 1, phase, duration)));
  });
  if (roles.head) rotations.push(angleTrack(roles.head.bones[0], oscillate(0, 3 * DEG, 1, 1, duration)));
  return { rotations, figure: bob(scene, 0.02 * height, 2, 0) };
}

function waddle(scene: Scene): Tracks {
  const swayed = sway(scene, 4 * DEG, 1);
  const bobbed = bob(scene, 0.025 * scene.height, 2, 0);
  const figure = swayed.figure.map((k, i) => ({ ...k, y: bobbed[2 * i]?.y ?? 0 }));
  return { rotations: swayed.rotations, figure };
}

/** The figure rises by `amount` px `cycles` times over the duration (y up = negative). */
function bob({ duration }: Scene, amount: number, cycles: number, angle: number): FigureKey[] {
  return oscillate(-amount / 2, amount / 2, cycles, 3, duration).map((k) => ({ time: k.time, x: 0, y: k.value, angle, easing: k.easing }));
}

function sway(scene: Scene, amplitude = 5 * DEG, cycles = Math.max(1, Math.round(scene.duration / 2))): Tracks {
  const { roles, duration } = scene;
  const figure = oscillate(0, amplitude, cycles, 0, duration).map((k) => ({ time: k.time, x: 0, y: 0, angle: k.value, easing: k.easing }));
  const rotations: RotationTrack[] = [];
  // Follow-through: head and arms lag the body by a quarter period, turning against it.
  if (roles.head) rotations.push(angleTrack(roles.head.bones[0], oscillate(0, -0.8 * amplitude, cycles, 3, duration)));
  for (const arm of roles.arms) rotations.push(angleTrack(arm.bones[0], oscillate(0, -1.6 * amplitude, cycles, 3, duration)));
  return { rotations, figure };
}

function jump(scene: Scene, substituted: Substitution[]): Tracks {
  const { roles, duration, height } = scene;
  const at = (f: number) => f * duration;
  const crouch = 0.05 * height;
  const leap = 0.25 * height;
  const figure: FigureKey[] = [
    { time: 0, x: 0, y: 0, angle: 0, easing: 'ease-in-out' },
    { time: at(0.2), x: 0, y: crouch, angle: 0, easing: 'ease-out' },
    { time: at(0.5), x: 0, y: -leap, angle: 0, easing: 'ease-in' },
    { time: at(0.8), x: 0, y: crouch * 0.6, angle: 0, easing: 'ease-in-out' },
    { time: duration, x: 0, y: 0, angle: 0, easing: 'ease-in-out' },
  ];
  const flight = (bone: number, value: number): RotationTrack => ({
    bone,
    keys: [
      { time: 0, angle: 0, easing: 'ease-in-out' },
      { time: at(0.2), angle: -0.3 * value, easing: 'ease-out' },
      { time: at(0.5), angle: value, easing: 'ease-in' },
      { time: at(0.8), angle: 0, easing: 'ease-in-out' },
      { time: duration, angle: 0, easing: 'ease-in-out' },
    ],
  });
  const rotations: RotationTrack[] = [];
  for (const arm of roles.arms) rotations.push(flight(arm.bones[0], toward(arm, -90 * DEG, 0.5)));
  for (const leg of roles.legs) rotations.push(flight(leg.bones[0], 10 * DEG * outward(leg)));
  if (roles.head) rotations.push(flight(roles.head.bones[0], 0));
  if (roles.legs.length === 0) substituted.push({ role: 'legs', instead: 'no legs found: the whole figure jumps, nothing tucks' });
  if (roles.arms.length === 0) substituted.push({ role: 'arms', instead: 'no arms found: no arms go up' });
  return { rotations, figure };
}

/** One track per bone: when two parts of a motion key the same bone, the first wins. */
function mergeTracks(tracks: RotationTrack[]): RotationTrack[] {
  const seen = new Set<number>();
  return tracks.filter((t) => !seen.has(t.bone) && seen.add(t.bone) !== undefined).sort((a, b) => a.bone - b.bone);
}
