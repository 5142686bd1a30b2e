import type { TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';

/** Per bone, the radii about its head joint between which its part blends in. */
export interface BlendRadii {
  /** ρ0 per bone, pixels: the farthest a vertex of the part that touches the rest of the body lies from the head. */
  readonly inner: Float64Array;
  /** ρ1 per bone, pixels (> ρ0): from here on the part moves fully with its bone. */
  readonly outer: Float64Array;
}

/**
 * The blend radii of every bone's part (its label and its descendants' labels) about its head joint.
 *
 * ρ0 = the largest distance from the head to a vertex of the part joined by a mesh edge to a vertex outside
 * it (at least one mesh spacing), so every point within ρ0 of the border stays put; ρ1 = max(ratio · ρ0,
 * ρ0 + minBand): the ramp is never steeper than `minBand` allows (a few mesh spacings, so that the linear
 * triangles follow the smooth twist of the angle blend).
 * @param mesh The deformation mesh (image pixels).
 * @param labels Per mesh vertex, its bone label or -1 (the root's own part).
 * @param joints Rest joints `[x0, y0, ...]`, image pixels.
 * @param hierarchy The bone hierarchy.
 * @param ratio ρ1 / ρ0 (> 1).
 * @param minBand Least ρ1 − ρ0, pixels.
 * @returns ρ0 and ρ1 per bone.
 * @example blendRadii(mesh, labels, rig.skeleton.joints, h, 2, 24).inner[k]
 */
export function blendRadii(mesh: TriMesh, labels: Int32Array, joints: Float64Array, hierarchy: BoneHierarchy, ratio: number, minBand = 0): BlendRadii {
  const { vertices, triangles } = mesh;
  const boneCount = hierarchy.boneHead.length;
  const inner = new Float64Array(boneCount);
  const { boneParent, boneHead } = hierarchy;
  const distance = (v: number, b: number) => Math.hypot(vertices[2 * v] - joints[2 * boneHead[b]], vertices[2 * v + 1] - joints[2 * boneHead[b] + 1]);
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const c = triangles[e % 3 === 2 ? e - 2 : e + 1];
    if (labels[a] === labels[c]) continue;
    // The parts holding a but not c are a's label and its ancestors below the first one that holds c too.
    for (let b = labels[a]; b >= 0 && !holds(boneParent, b, labels[c]); b = boneParent[b]) inner[b] = Math.max(inner[b], distance(a, b));
    for (let b = labels[c]; b >= 0 && !holds(boneParent, b, labels[a]); b = boneParent[b]) inner[b] = Math.max(inner[b], distance(c, b));
  }
  const spacing = meanEdge(mesh);
  const outer = new Float64Array(boneCount);
  for (let b = 0; b < boneCount; b++) {
    inner[b] = Math.max(inner[b], spacing);
    outer[b] = Math.max(ratio * inner[b], inner[b] + minBand);
  }
  return { inner, outer };
}

/** True when bone `b`'s part holds label `label` (b is the label or one of its ancestors). */
function holds(boneParent: Int32Array, b: number, label: number): boolean {
  for (let k = label; k >= 0; k = boneParent[k]) if (k === b) return true;
  return false;
}

function meanEdge(mesh: TriMesh): number {
  const { vertices, triangles } = mesh;
  let sum = 0;
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const c = triangles[e % 3 === 2 ? e - 2 : e + 1];
    sum += Math.hypot(vertices[2 * a] - vertices[2 * c], vertices[2 * a + 1] - vertices[2 * c + 1]);
  }
  return triangles.length > 0 ? sum / triangles.length : 0;
}
