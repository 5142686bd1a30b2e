import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { poseSkeleton, type SkeletonPose } from '../hierarchy/poseSkeleton.ts';
import { limbChain } from './limbChain.ts';

/** Options of {@link solveIK}, merged over complete defaults. */
export interface IKOptions {
  /**
   * Joint limits, 2 per bone (`[min0, max0, min1, max1, ...]`, radians): bone k's local angle (its turn
   * relative to its parent, 0 = as at rest) stays in [min, max]. NaN or ±Infinity = no limit. Default none.
   */
  readonly limits?: Float64Array;
  /** Stop when the end joint is this close to the target, pixels. Default 0.05. */
  readonly tolerance?: number;
  /** Largest number of CCD sweeps over the chain. Default 200. */
  readonly iterations?: number;
}

/** What {@link solveIK} found. */
export interface IKResult {
  /** The new pose: the input's angles with the chain's bones changed (same `root`). */
  readonly pose: SkeletonPose;
  /** The chain's bones, base first. */
  readonly chain: Uint32Array;
  /** Distance in pixels from the end joint to the target in the new pose. */
  readonly error: number;
}

/**
 * Inverse kinematics by cyclic coordinate descent (CCD): drags a limb's end joint towards a target, bending
 * the chain back to the nearest branch point; returns local angles for `poseSkeleton`, so IK feeds the same
 * skinning as FK.
 *
 * Why CCD and not FABRIK: CCD works on the joint angles themselves, so a joint limit is a clamp of the very
 * number `poseSkeleton` reads, and the result needs no conversion from positions back to angles.
 * A target beyond the chain's reach (distance from the base ≥ the sum of the bone lengths) is solved
 * directly: the chain straight, pointing at the target (then limits, if any, clamp it and CCD refines).
 * Otherwise CCD sweeps from the last bone to the first, turning each about its head so the end points at
 * the target, until within `tolerance` or `iterations` sweeps; where a sweep gains less than half a percent
 * (CCD crawls on a nearly straight or folded chain: a reachable target of char3's arm was still 0.5 px away
 * after 200 sweeps), damped least squares on the whole chain finishes the solve (`polish`, up to 50 steps).
 * @param hierarchy From `buildBoneHierarchy`.
 * @param restJoints Rest joint positions `[x0, y0, ...]`, image pixels (origin top-left, y down).
 * @param pose The current pose (angles per bone, radians, positive = clockwise on screen); not modified.
 * @param endJoint The joint to drag (a limb's end); see `limbChain`.
 * @param targetX Target x in image pixels.
 * @param targetY Target y in image pixels.
 * @param options Limits, tolerance, iterations.
 * @returns The new pose, the chain and the remaining distance to the target.
 * @throws HoneError `BAD_COORDINATES` for a non-finite target; `BAD_ARGUMENT` for a bad joint or limits array.
 * @example const { pose } = solveIK(h, rig.skeleton.joints, pose, hand, 120, 80);
 */
export function solveIK(
  hierarchy: BoneHierarchy,
  restJoints: Float64Array,
  pose: SkeletonPose,
  endJoint: number,
  targetX: number,
  targetY: number,
  options: IKOptions = {},
): IKResult {
  if (!Number.isFinite(targetX) || !Number.isFinite(targetY)) throw new HoneError('BAD_COORDINATES', `IK target (${targetX}, ${targetY}) is not a finite point`);
  const boneCount = hierarchy.boneHead.length;
  const limits = options.limits;
  if (limits && limits.length !== 2 * boneCount) throw new HoneError('BAD_ARGUMENT', `joint limits hold ${limits.length} numbers for ${boneCount} bones (want 2 per bone)`);
  const tolerance = options.tolerance ?? 0.05;
  const iterations = options.iterations ?? 200;
  const chain = limbChain(hierarchy, endJoint);
  const angles = Float64Array.from(pose.angles);
  const current = (): SkeletonPose => (pose.root ? { angles, root: pose.root } : { angles });
  let posed = poseSkeleton(hierarchy, restJoints, current()).joints;
  const base = hierarchy.boneHead[chain[0]];
  if (straightIfUnreachable(hierarchy, restJoints, posed, chain, angles, base, targetX, targetY)) {
    clampChain(chain, angles, limits);
    posed = poseSkeleton(hierarchy, restJoints, current()).joints;
    if (!limits) return { pose: current(), chain, error: distanceTo(posed, endJoint, targetX, targetY) };
  }
  const points = new Float64Array(2 * (chain.length + 1));
  let error = distanceTo(posed, endJoint, targetX, targetY);
  for (let sweep = 0; sweep < iterations && error > tolerance; sweep++) {
    // Chain joints in posed space: points[i] is bone i's head, the last the end joint.
    for (let i = 0; i < chain.length; i++) copyJoint(posed, hierarchy.boneHead[chain[i]], points, i);
    copyJoint(posed, endJoint, points, chain.length);
    for (let i = chain.length - 1; i >= 0; i--) ccdStep(points, i, chain, angles, limits, targetX, targetY);
    posed = poseSkeleton(hierarchy, restJoints, current()).joints;
    const before = error;
    error = distanceTo(posed, endJoint, targetX, targetY);
    // CCD crawls where the chain is nearly straight or folded (each bone's turn undoes the last one's): from
    // there, damped least squares on the whole chain at once converges in a few steps.
    if (error > tolerance && before - error < STALL * before) break;
  }
  if (error > tolerance) error = polish(hierarchy, restJoints, current, angles, chain, endJoint, limits, targetX, targetY, tolerance, error);
  return { pose: current(), chain, error };
}

/** A CCD sweep that gains less than this fraction of the remaining distance hands over to `polish`. */
const STALL = 0.005;
/** Most damped least-squares steps of `polish`. */
const POLISH_STEPS = 50;

/**
 * Damped least squares (Levenberg–Marquardt on the chain's angles): each step moves every chain bone at once,
 * Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ (target − end), J the 2 × n Jacobian of the end joint (for bone i about its posed head
 * h_i: (−(e_y − h_y), e_x − h_x), pixels per radian), λ a hundredth of the chain's reach (damping where the chain
 * is straight). Limits clamp each step. Keeps the best pose met; returns its distance to the target, pixels.
 */
function polish(
  hierarchy: BoneHierarchy,
  restJoints: Float64Array,
  current: () => SkeletonPose,
  angles: Float64Array,
  chain: Uint32Array,
  endJoint: number,
  limits: Float64Array | undefined,
  tx: number,
  ty: number,
  tolerance: number,
  start: number,
): number {
  const best = Float64Array.from(angles);
  let bestError = start;
  const jx = new Float64Array(chain.length);
  const jy = new Float64Array(chain.length);
  let posed = poseSkeleton(hierarchy, restJoints, current()).joints;
  const damping = (0.01 * chainLength(hierarchy, restJoints, chain)) ** 2;
  for (let step = 0; step < POLISH_STEPS && bestError > tolerance; step++) {
    const [ex, ey] = [posed[2 * endJoint], posed[2 * endJoint + 1]];
    let [a11, a12, a22] = [damping, 0, damping];
    for (let i = 0; i < chain.length; i++) {
      const h = hierarchy.boneHead[chain[i]];
      jx[i] = -(ey - posed[2 * h + 1]);
      jy[i] = ex - posed[2 * h];
      a11 += jx[i] * jx[i];
      a12 += jx[i] * jy[i];
      a22 += jy[i] * jy[i];
    }
    const det = a11 * a22 - a12 * a12;
    if (!(det > 0)) break;
    const [rx, ry] = [tx - ex, ty - ey];
    const wx = (a22 * rx - a12 * ry) / det;
    const wy = (a11 * ry - a12 * rx) / det;
    for (let i = 0; i < chain.length; i++) angles[chain[i]] = clamp(angles[chain[i]] + jx[i] * wx + jy[i] * wy, limits, chain[i]);
    posed = poseSkeleton(hierarchy, restJoints, current()).joints;
    const error = distanceTo(posed, endJoint, tx, ty);
    if (error < bestError) {
      bestError = error;
      best.set(angles);
    }
  }
  angles.set(best);
  return bestError;
}

/** Turns chain bone i about its head so the end points at the target (within limits), carrying the points below. */
function ccdStep(points: Float64Array, i: number, chain: Uint32Array, angles: Float64Array, limits: Float64Array | undefined, tx: number, ty: number): void {
  const last = chain.length;
  const px = points[2 * i];
  const py = points[2 * i + 1];
  const ex = points[2 * last] - px;
  const ey = points[2 * last + 1] - py;
  if ((ex === 0 && ey === 0) || (tx === px && ty === py)) return;
  const want = wrap(Math.atan2(ty - py, tx - px) - Math.atan2(ey, ex));
  const k = chain[i];
  const before = angles[k];
  angles[k] = clamp(before + want, limits, k);
  const turn = angles[k] - before;
  const cos = Math.cos(turn);
  const sin = Math.sin(turn);
  for (let q = i + 1; q <= last; q++) {
    const dx = points[2 * q] - px;
    const dy = points[2 * q + 1] - py;
    points[2 * q] = px + cos * dx - sin * dy;
    points[2 * q + 1] = py + sin * dx + cos * dy;
  }
}

/** When the target is out of reach, sets the chain straight towards it and returns true. */
function straightIfUnreachable(
  hierarchy: BoneHierarchy,
  rest: Float64Array,
  posed: Float64Array,
  chain: Uint32Array,
  angles: Float64Array,
  base: number,
  tx: number,
  ty: number,
): boolean {
  const { boneHead, boneTail } = hierarchy;
  const length = chainLength(hierarchy, rest, chain);
  const bx = posed[2 * base];
  const by = posed[2 * base + 1];
  if (Math.hypot(tx - bx, ty - by) < length) return false;
  const aim = Math.atan2(ty - by, tx - bx);
  // Posed direction of bone k = its rest direction + the sum of the chain's angles down to k + the turn above the chain.
  const first = chain[0];
  const restDirection = (k: number) => Math.atan2(rest[2 * boneTail[k] + 1] - rest[2 * boneHead[k] + 1], rest[2 * boneTail[k]] - rest[2 * boneHead[k]]);
  const tail = boneTail[first];
  const posedDirection = Math.atan2(posed[2 * tail + 1] - by, posed[2 * tail] - bx);
  angles[first] = wrap(angles[first] + aim - posedDirection);
  for (let i = 1; i < chain.length; i++) angles[chain[i]] = wrap(restDirection(chain[i - 1]) - restDirection(chain[i]));
  return true;
}

/** The sum of the chain's rest bone lengths, pixels: how far its end can reach from its base. */
function chainLength(hierarchy: BoneHierarchy, rest: Float64Array, chain: Uint32Array): number {
  const { boneHead, boneTail } = hierarchy;
  let length = 0;
  for (const k of chain) length += Math.hypot(rest[2 * boneTail[k]] - rest[2 * boneHead[k]], rest[2 * boneTail[k] + 1] - rest[2 * boneHead[k] + 1]);
  return length;
}

function clampChain(chain: Uint32Array, angles: Float64Array, limits: Float64Array | undefined): void {
  for (const k of chain) angles[k] = clamp(angles[k], limits, k);
}

function clamp(angle: number, limits: Float64Array | undefined, k: number): number {
  if (!limits) return angle;
  const lo = limits[2 * k];
  const hi = limits[2 * k + 1];
  if (lo > angle) return lo;
  if (hi < angle) return hi;
  return angle;
}

function wrap(angle: number): number {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}

function copyJoint(from: Float64Array, j: number, to: Float64Array, i: number): void {
  to[2 * i] = from[2 * j];
  to[2 * i + 1] = from[2 * j + 1];
}

function distanceTo(posed: Float64Array, j: number, x: number, y: number): number {
  return Math.hypot(posed[2 * j] - x, posed[2 * j + 1] - y);
}
