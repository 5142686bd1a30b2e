import FlatQueue from 'flatqueue';
import type { TriMesh } from '../types.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { vertexAdjacency } from '../math/vertexAdjacency.ts';
import { spreadEdgeDistances } from '../math/spreadEdgeDistances.ts';
import { isAncestorPart } from '../hierarchy/isAncestorPart.ts';

/** Options of {@link findSeamBands}. */
export interface SeamBandOptions {
  /** The band's reach on each side of a joint's seam, in the limb's half-widths there (> 0). Default 1.5. */
  readonly reach?: number;
  /** Least reach, in mesh spacings (≥ 0). Default 2. */
  readonly minReach?: number;
  /**
   * Largest share of a part's depth (its farthest vertex from any seam) a band may take (0–1), for parts with
   * bones below them (an upper arm, a chest). Default 1: a band may reach all but the part's deepest vertices.
   */
  readonly depthShare?: number;
  /** The same for the parts at the limbs' ends (bones with no child: a hand, a foot, a head). Default 0.5. */
  readonly endDepthShare?: number;
}

/**
 * The seam bands of a labelled deformation mesh: the vertices near a border between two parts, which a jointed
 * skin leaves free to bend (`precomputeJointedSkin`), the others moving rigidly with their part's bone.
 *
 * Each bone's hinge seam (the mesh edges between its part and an ancestor's: where the limb leaves its parent) gets a reach on both
 * sides: `reach` times the limb's half-width at the seam (half the seam's length), at least `minReach` mesh
 * spacings. A vertex is in a band when its distance along mesh edges (Dijkstra, pixels) to the nearest seam
 * vertex is under that seam's reach, and under `depthShare` (`endDepthShare` at a limb's end) of its own part's
 * depth, so that every part keeps a core that follows its bone exactly. Why two shares: the wider a band, the
 * fewer triangles fold where a limb turned about a pivot deep in the body presses into it (single bones at ±45°
 * and ±90° on the shared characters, ARAP alone before `untangleTriangles` and `settleStillSeams`: 3,316 folded at 0.5 and 0.5, 1,260 at 1
 * and 1); but a hand wholly in a band lags its bone (up to 56 % of its travel at 1 and 1). With 1 and 0.5:
 * 1,376 folded (203 untangled), ends lag 0.7 % of their travel on the mean, 14 % at most (spikeMan's foot,
 * 7 px). Seams between parts that are not parent and child (a hand touching a leg) take the narrower reach of
 * the two bones.
 * @param mesh The deformation mesh (image pixels): vertices `[x0, y0, ...]`, triangles 3 ids each.
 * @param labels Per vertex, its bone id or -1 (the root's own part), e.g. `labelSkinParts`.
 * @param hierarchy The bone hierarchy the labels refer to.
 * @param spacing The mesh's spacing, pixels (> 0).
 * @param options See {@link SeamBandOptions}.
 * @returns Per vertex, 1 in a seam band, else 0.
 * @example const bands = findSeamBands(deformation, labels, hierarchy, deformation.spacing)
 */
export function findSeamBands(mesh: TriMesh, labels: Int32Array, hierarchy: BoneHierarchy, spacing: number, options: SeamBandOptions = {}): Uint8Array {
  const reach = options.reach ?? 1.5;
  const minReach = (options.minReach ?? 2) * spacing;
  const depthShare = options.depthShare ?? 1;
  const endDepthShare = options.endDepthShare ?? 0.5;
  const { vertices, triangles } = mesh;
  const vertexCount = labels.length;
  const boneCount = hierarchy.boneHead.length;
  const { starts, others } = vertexAdjacency(triangles, vertexCount);
  // The hinge seam's bone of two touching labels: the deeper one when one holds the other, else -2 (a contact).
  const hingeOf = (a: number, b: number): number => {
    if (isAncestorPart(hierarchy.boneParent, a, b)) return b;
    if (isAncestorPart(hierarchy.boneParent, b, a)) return a;
    return -2;
  };
  // Per bone, the farthest apart two of its hinge seam's vertices lie: twice the limb's half-width there.
  const seamSpan = new Float64Array(boneCount);
  const seamVertices: number[][] = Array.from({ length: boneCount }, () => []);
  for (let v = 0; v < vertexCount; v++) {
    for (let p = starts[v]; p < starts[v + 1]; p++) {
      const u = others[p];
      if (labels[u] !== labels[v] && labels[v] >= 0 && hingeOf(labels[v], labels[u]) === labels[v]) {
        seamVertices[labels[v]].push(v);
        break;
      }
    }
  }
  for (let k = 0; k < boneCount; k++) {
    const seam = seamVertices[k];
    for (let i = 0; i < seam.length; i++) {
      for (let j = i + 1; j < seam.length; j++) {
        seamSpan[k] = Math.max(seamSpan[k], Math.hypot(vertices[2 * seam[i]] - vertices[2 * seam[j]], vertices[2 * seam[i] + 1] - vertices[2 * seam[j] + 1]));
      }
    }
  }
  const reachOf = (k: number) => Math.max(minReach, (reach * seamSpan[k]) / 2);
  // Multi-source Dijkstra from every seam vertex, each carrying its seam's reach.
  const distance = new Float64Array(vertexCount).fill(Infinity);
  const sourceReach = new Float64Array(vertexCount);
  const queue = new FlatQueue<number>();
  for (let v = 0; v < vertexCount; v++) {
    let best = Infinity;
    for (let p = starts[v]; p < starts[v + 1]; p++) {
      const u = others[p];
      if (labels[u] === labels[v]) continue;
      const k = hingeOf(labels[v], labels[u]);
      const r = k >= 0 ? reachOf(k) : Math.min(labels[v] >= 0 ? reachOf(labels[v]) : Infinity, labels[u] >= 0 ? reachOf(labels[u]) : Infinity);
      best = Math.min(best, r);
    }
    if (best === Infinity) continue;
    distance[v] = 0;
    sourceReach[v] = best;
    queue.push(v, 0);
  }
  spreadEdgeDistances(vertices, starts, others, distance, queue, Infinity, (to, from) => (sourceReach[to] = sourceReach[from]));
  // Each part's depth: its vertex farthest from any seam.
  const partDepth = new Float64Array(boneCount + 1);
  for (let v = 0; v < vertexCount; v++) {
    const slot = labels[v] >= 0 ? labels[v] : boneCount;
    if (Number.isFinite(distance[v])) partDepth[slot] = Math.max(partDepth[slot], distance[v]);
  }
  // Limb ends: bones with no child (the root's own part is none).
  const leaf = new Uint8Array(boneCount + 1).fill(1);
  for (let k = 0; k < boneCount; k++) if (hierarchy.boneParent[k] >= 0) leaf[hierarchy.boneParent[k]] = 0;
  leaf[boneCount] = 0;
  const bands = new Uint8Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    const slot = labels[v] >= 0 ? labels[v] : boneCount;
    if (distance[v] < sourceReach[v] && distance[v] < (leaf[slot] ? endDepthShare : depthShare) * partDepth[slot]) bands[v] = 1;
  }
  return bands;
}
