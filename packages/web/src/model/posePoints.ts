import { rotatePart } from '../../../core/src/deform/rotatePart.ts';
import type { RigData, RotateCommand } from './types.ts';
import { triangleAt } from './barycentric.ts';

/** The rig's points after a pose: mesh vertices and skeleton joints, `[x0, y0, ...]` in image pixels. */
export interface PosedPoints {
  readonly vertices: Float64Array;
  readonly joints: Float64Array;
}

/** The rest pose: the rig's own points (not copied; never mutated). */
export function restPoints(rig: RigData): PosedPoints {
  return { vertices: rig.mesh.vertices, joints: rig.skeleton.joints };
}

/**
 * Replays rotations over the rest mesh, in order: each turns its region about its pivot joint where that
 * joint is after the rotations before it (forward kinematics, so successive rotations compose).
 */
export function posePoints(rig: RigData, pose: readonly RotateCommand[], from: PosedPoints = restPoints(rig)): PosedPoints {
  let points = from;
  for (const cmd of pose) points = applyRotation(rig, points, cmd, cmd.angle);
  return points;
}

/**
 * One rotation of `cmd`'s region by `angle` (radians, clockwise on screen) about its pivot joint's current place.
 * Mesh vertices rotate through core's `rotatePart`; a joint rotates with them when the triangle that holds it
 * is in the region (the pivot itself stays put).
 */
export function applyRotation(rig: RigData, points: PosedPoints, cmd: Pick<RotateCommand, 'pivotJoint' | 'region'>, angle: number): PosedPoints {
  const px = points.joints[2 * cmd.pivotJoint];
  const py = points.joints[2 * cmd.pivotJoint + 1];
  const vertices = rotatePart(points.vertices, rig.mesh.triangles, cmd.region, px, py, angle);
  const joints = points.joints.slice();
  const inRegion = regionSet(rig.mesh.triangles.length / 3, cmd.region);
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  const jointTriangles = jointHomes(rig);
  for (let j = 0; j < jointTriangles.length; j++) {
    const t = jointTriangles[j];
    if (j === cmd.pivotJoint || t < 0 || !inRegion[t]) continue;
    const dx = joints[2 * j] - px;
    const dy = joints[2 * j + 1] - py;
    joints[2 * j] = px + cos * dx - sin * dy;
    joints[2 * j + 1] = py + sin * dx + cos * dy;
  }
  return { vertices, joints };
}

/** A per-triangle membership table of a sorted region. */
export function regionSet(triangleCount: number, region: Uint32Array): Uint8Array {
  const set = new Uint8Array(triangleCount);
  for (let i = 0; i < region.length; i++) set[region[i]] = 1;
  return set;
}

const homes = new WeakMap<RigData, Int32Array>();

/** Per joint, the rest triangle that carries it: its own, or for a joint without one, the one it lies in. */
function jointHomes(rig: RigData): Int32Array {
  let h = homes.get(rig);
  if (h) return h;
  h = Int32Array.from(rig.skeleton.jointTriangles);
  for (let j = 0; j < h.length; j++) {
    if (h[j] < 0) h[j] = triangleAt(rig.mesh, rig.mesh.vertices, rig.skeleton.joints[2 * j], rig.skeleton.joints[2 * j + 1]);
  }
  homes.set(rig, h);
  return h;
}
