import { HoneError } from '../errors.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';

/**
 * The IK chain of a limb: the bones from the nearest branch point (a joint where three or more bones meet)
 * or the root down to the given joint, base first.
 * @param hierarchy From `buildBoneHierarchy`.
 * @param endJoint The joint dragged (a hand, a foot, a tail's tip; any joint but the root).
 * @returns Bone ids, the first hanging from the chain's fixed base joint, the last ending at `endJoint`.
 * @throws HoneError `BAD_ARGUMENT` when `endJoint` is not a joint or is the root (nothing to bend).
 * @example limbChain(h, handJoint) // [upperArm, forearm]
 */
export function limbChain(hierarchy: BoneHierarchy, endJoint: number): Uint32Array {
  const { jointParent, jointBone, boneHead, root } = hierarchy;
  if (!(Number.isInteger(endJoint) && endJoint >= 0 && endJoint < jointParent.length) || jointBone[endJoint] < 0) {
    throw new HoneError('BAD_ARGUMENT', `joint ${endJoint} is not a joint below the root ${root}`);
  }
  const degree = new Int32Array(jointParent.length);
  for (let k = 0; k < boneHead.length; k++) {
    degree[boneHead[k]]++;
    degree[hierarchy.boneTail[k]]++;
  }
  const bones: number[] = [];
  for (let j = endJoint; jointBone[j] >= 0; j = jointParent[j]) {
    bones.push(jointBone[j]);
    const up = jointParent[j];
    if (up === root || degree[up] >= 3) break;
  }
  return Uint32Array.from(bones.reverse());
}
