/**
 * True when part `a` holds part `b` strictly below it in the bone hierarchy: `a` is the root's own part (-1) and `b`
 * a bone, or `a` is a bone on `b`'s chain of parents.
 * @param boneParent Per bone, its parent bone or -1 (`BoneHierarchy.boneParent`).
 * @param a A bone id, or -1 for the root's own part.
 * @param b A bone id, or -1 for the root's own part.
 * @returns Whether `a` is a strict ancestor of `b`.
 * @example isAncestorPart(hierarchy.boneParent, -1, 3) // true: the root's part holds every bone
 */
export function isAncestorPart(boneParent: Int32Array, a: number, b: number): boolean {
  if (b < 0 || a === b) return false;
  if (a < 0) return true;
  for (let k = boneParent[b]; k >= 0; k = boneParent[k]) if (k === a) return true;
  return false;
}
