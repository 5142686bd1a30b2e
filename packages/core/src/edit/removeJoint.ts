import { JointKind } from '../types.ts';
import type { WorkingSkeleton } from './toWorkingSkeleton.ts';

/**
 * Removes joint j, in place; joints after it move down one id.
 * - degree 2 (a bend): its two bones become one, their axis paths joined at j's vertex;
 *
 *       a ──k── j ──m── b    →    a ────k──── b      (the lower bone id is kept)
 *
 * - degree 1 (an end): its bone goes too (the twig is dropped); the joint at the bone's other end is then an
 *   end, bend or branch by its remaining degree;
 * - degree 3 or more (a branch): not removed: the parts meeting there would fall apart.
 * @param w The working skeleton (image pixels); changed only when the joint is removed.
 * @param j The joint.
 * @returns Null when done, else why not.
 * @example removeJoint(w, 4)
 */
export function removeJoint(w: WorkingSkeleton, j: number): string | null {
  const bones: number[] = [];
  for (let k = 0; k < w.bones.length >> 1; k++) if (w.bones[2 * k] === j || w.bones[2 * k + 1] === j) bones.push(k);
  if (bones.length === 0) return `joint ${j} has no bone`;
  if (bones.length >= 3) return `joint ${j} is a branch point of ${bones.length} bones: remove the limbs beyond it first`;
  if (bones.length === 1) {
    if (w.bones.length === 2) return `joint ${j} ends the skeleton's only bone`;
    const k = bones[0];
    const other = w.bones[2 * k] === j ? w.bones[2 * k + 1] : w.bones[2 * k];
    dropBone(w, k);
    w.kinds[other] = kindOfDegree(degreeOf(w, other));
  } else {
    const reason = mergeAt(w, j, bones[0], bones[1]);
    if (reason) return reason;
  }
  dropJoint(w, j);
  return null;
}

/** Joins bones k < m that meet at joint j into bone k, from k's far joint to m's; m is dropped. */
function mergeAt(w: WorkingSkeleton, j: number, k: number, m: number): string | null {
  const a = w.bones[2 * k] === j ? w.bones[2 * k + 1] : w.bones[2 * k];
  const b = w.bones[2 * m] === j ? w.bones[2 * m + 1] : w.bones[2 * m];
  if (a === b) return `merging at joint ${j} would join joint ${a} to itself`;
  // Orient both paths towards and away from j, then join them at j's shared axis vertex.
  const first = w.bones[2 * k] === j ? [...w.paths[k]].reverse() : w.paths[k];
  const second = w.bones[2 * m] === j ? w.paths[m] : [...w.paths[m]].reverse();
  const joined = first[first.length - 1] === second[0] ? [...first, ...second.slice(1)] : [...first, ...second];
  w.bones[2 * k] = a;
  w.bones[2 * k + 1] = b;
  w.paths[k] = joined;
  dropBone(w, m);
  return null;
}

function dropBone(w: WorkingSkeleton, k: number): void {
  w.bones.splice(2 * k, 2);
  w.paths.splice(k, 1);
}

/** Removes joint j's entries and renumbers the bones' joints above it. */
function dropJoint(w: WorkingSkeleton, j: number): void {
  w.joints.splice(2 * j, 2);
  w.kinds.splice(j, 1);
  w.triangles.splice(j, 1);
  w.widths.splice(j, 1);
  for (let i = 0; i < w.bones.length; i++) if (w.bones[i] > j) w.bones[i]--;
}

function degreeOf(w: WorkingSkeleton, j: number): number {
  let degree = 0;
  for (const b of w.bones) if (b === j) degree++;
  return degree;
}

function kindOfDegree(degree: number): number {
  return degree === 1 ? JointKind.end : degree === 2 ? JointKind.bend : JointKind.branch;
}
