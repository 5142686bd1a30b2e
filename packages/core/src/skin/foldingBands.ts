import type { TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { poseSkeleton } from '../hierarchy/poseSkeleton.ts';
import { skinVertices } from './skinVertices.ts';
import { blendShare } from './blendShare.ts';
import type { SkinWeights } from './computeSkinWeights.ts';

/** Seeded test poses beyond the sign patterns: enough to meet most overlaps, few enough to stay cheap. */
const RANDOM_POSES = 8;

/**
 * The bones whose blend bands fold a triangle in compound poses: every bone turned by ±`turn` together (all
 * one way, all the other, alternating by depth both ways) and a few seeded random poses within ±`turn`; and
 * each bone alone by ±`singleTurn`, through the weights as assembled (`tuneBlendBands` checks the exact twist,
 * the 4 slots and the share rounding must not undo that).
 *
 * Why: one bone's band is checked alone (`tuneBlendBands`); where an ancestor's band overlaps it, the two
 * twists compose. The continuous composition keeps areas, but its shear is about the product of the two, and
 * linear triangles a few pixels wide can fold under it. The bone blamed for a folded triangle is, per vertex,
 * the deepest chain level partly turned at rest (else the deepest level): widening it lowers the product most
 * and does not move its ancestors' bands.
 * @param mesh The deformation mesh (image pixels).
 * @param weights Angle-mode weights (`computeSkinWeights`: pivots, inner and outer radii).
 * @param hierarchy The bone hierarchy.
 * @param joints Rest joints `[x0, y0, ...]`, image pixels.
 * @param turn The largest turn of each bone, radians.
 * @param singleTurn The turn of each bone alone, radians (default `turn`).
 * @returns Per bone, 1 where its band should widen.
 * @example const widen = foldingBands(mesh, weights, h, rig.skeleton.joints, Math.PI / 2)
 */
export function foldingBands(mesh: TriMesh, weights: SkinWeights, hierarchy: BoneHierarchy, joints: Float64Array, turn: number, singleTurn = turn): Uint8Array {
  const boneCount = hierarchy.boneHead.length;
  const blame = new Uint8Array(boneCount);
  const posed = new Float64Array(mesh.vertices.length);
  const depth = new Int32Array(boneCount);
  for (let i = 0; i < hierarchy.order.length; i++) {
    const k = hierarchy.order[i];
    depth[k] = hierarchy.boneParent[k] >= 0 ? depth[hierarchy.boneParent[k]] + 1 : 0;
  }
  let seed = 12345;
  const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  for (let p = 0; p < 4 + RANDOM_POSES + 2 * boneCount; p++) {
    const angles = new Float64Array(boneCount);
    const single = p - 4 - RANDOM_POSES;
    for (let k = 0; k < boneCount; k++) {
      const sign = p === 0 ? 1 : p === 1 ? -1 : p === 2 ? (depth[k] % 2 ? 1 : -1) : p === 3 ? (depth[k] % 2 ? -1 : 1) : single < 0 ? 2 * random() - 1 : 0;
      angles[k] = sign * turn;
    }
    if (single >= 0) angles[single >> 1] = single & 1 ? -singleTurn : singleTurn;
    skinVertices(mesh.vertices, weights, poseSkeleton(hierarchy, joints, { angles }).transforms, posed);
    const { triangles } = mesh;
    for (let t = 0; t < triangles.length; t += 3) {
      if (twiceArea(posed, triangles[t], triangles[t + 1], triangles[t + 2]) > 0) continue;
      for (let c = 0; c < 3; c++) blameVertex(mesh.vertices, weights, triangles[t + c], boneCount, blame);
    }
  }
  return blame;
}

/** Marks the deepest chain level of vertex v that is partly turned at rest (else its deepest level). */
function blameVertex(rest: Float64Array, weights: SkinWeights, v: number, boneCount: number, blame: Uint8Array): void {
  const { bones, pivots, inner, outer } = weights;
  let deepest = -1;
  let partial = -1;
  for (let i = 1; i < 4; i++) {
    const k = bones[4 * v + i];
    if (k >= boneCount) break;
    deepest = k;
    const share = blendShare(Math.hypot(rest[2 * v] - pivots![2 * k], rest[2 * v + 1] - pivots![2 * k + 1]), inner![k], outer![k]);
    if (share > 0 && share < 1) partial = k;
  }
  const k = partial >= 0 ? partial : deepest;
  if (k >= 0) blame[k] = 1;
}

/** Twice the signed area of a triangle, positive for the mesh's counter-clockwise-on-screen order. */
function twiceArea(p: Float64Array, a: number, b: number, c: number): number {
  return (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]) - (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1]);
}
