import FlatQueue from 'flatqueue';
import type { TriMesh } from '../types.ts';
import { vertexAdjacency } from '../math/vertexAdjacency.ts';
import { spreadEdgeDistances } from '../math/spreadEdgeDistances.ts';
import type { BoneHierarchy } from '../hierarchy/buildBoneHierarchy.ts';
import { isAncestorPart } from '../hierarchy/isAncestorPart.ts';

/** Every seam of a labelled mesh (a pair of touching part labels) with each band vertex's distance from it. */
export interface SeamDistances {
  /** The two part labels of each seam, 2 per seam (bone ids, -1 for the root's own part), the smaller first. */
  readonly pairs: Int32Array;
  /** Per seam, its reach in pixels: `reach` times half the seam's span, at least `minReach`. */
  readonly reach: Float64Array;
  /** The band vertices, ascending (the only vertices `settleStillSeams` moves). */
  readonly bandVertices: Int32Array;
  /**
   * Per seam s and band vertex i (`bandVertices[i]`), at `s · bandVertices.length + i`: its distance along mesh
   * edges from the seam in the seam's reaches (pixels ÷ `reach[s]`; Infinity when no path).
   */
  readonly relativeDistance: Float32Array;
}

/**
 * The seams between a jointed skin's parts and how far each band vertex lies from each, for `settleStillSeams`.
 *
 * A seam is a pair of labels with touching vertices (a hinge: a bone and an ancestor's part; a contact: two parts
 * that touch). Its span is the farthest apart two of its vertices lie (on the bone's side for a hinge: twice the
 * limb's half-width there), its reach `reach` times half of it, at least `minReach`, as `findSeamBands` sets its bands. Distances are Dijkstra along
 * mesh edges from the seam's vertices (on both sides), `spreadEdgeDistances`.
 * @param mesh The deformation mesh (image pixels): vertices `[x0, y0, ...]`, triangles 3 ids each.
 * @param labels Per vertex, its bone id or -1 (the root's own part).
 * @param bands Per vertex, 1 in a seam band (`findSeamBands`).
 * @param hierarchy The bone hierarchy the labels refer to.
 * @param reach In half-spans (> 0), as `SeamBandOptions.reach`. Default 1.5.
 * @param minReach Least reach in pixels (≥ 0).
 * @param within How many reaches from a seam to measure (> 0); farther vertices get Infinity. Default Infinity.
 * @returns The seams, their reaches and the band vertices' relative distances.
 * @example const seams = measureSeamDistances(mesh, labels, bands, hierarchy, 1.5, 2 * mesh.spacing, 2)
 */
export function measureSeamDistances(mesh: TriMesh, labels: Int32Array, bands: Uint8Array, hierarchy: BoneHierarchy, reach = 1.5, minReach = 0, within = Infinity): SeamDistances {
  const { vertices, triangles } = mesh;
  const vertexCount = labels.length;
  const { starts, others } = vertexAdjacency(triangles, vertexCount);
  // The seams: pairs of touching labels, each with its vertices.
  const seamOf = new Map<string, number>();
  const pairs: number[] = [];
  const seamVertices: number[][] = [];
  for (let v = 0; v < vertexCount; v++) {
    const seen = new Set<number>();
    for (let p = starts[v]; p < starts[v + 1]; p++) {
      const u = others[p];
      if (labels[u] === labels[v] || seen.has(labels[u])) continue;
      seen.add(labels[u]);
      const a = Math.min(labels[u], labels[v]);
      const b = Math.max(labels[u], labels[v]);
      const key = `${a} ${b}`;
      let s = seamOf.get(key);
      if (s === undefined) {
        seamOf.set(key, (s = pairs.length >> 1));
        pairs.push(a, b);
        seamVertices.push([]);
      }
      seamVertices[s].push(v);
    }
  }
  const bandVertices: number[] = [];
  for (let v = 0; v < vertexCount; v++) if (bands[v]) bandVertices.push(v);
  const seamCount = seamVertices.length;
  const reaches = new Float64Array(seamCount);
  const relativeDistance = new Float32Array(seamCount * bandVertices.length);
  const distance = new Float64Array(vertexCount);
  const queue = new FlatQueue<number>();
  for (let s = 0; s < seamCount; s++) {
    const seam = seamVertices[s];
    const [a, b] = [pairs[2 * s], pairs[2 * s + 1]];
    const bone = isAncestorPart(hierarchy.boneParent, a, b) ? b : isAncestorPart(hierarchy.boneParent, b, a) ? a : null;
    const side = bone === null ? seam : seam.filter((v) => labels[v] === bone);
    let span = 0;
    for (let i = 0; i < side.length; i++) {
      for (let j = i + 1; j < side.length; j++) {
        span = Math.max(span, Math.hypot(vertices[2 * side[i]] - vertices[2 * side[j]], vertices[2 * side[i] + 1] - vertices[2 * side[j] + 1]));
      }
    }
    // Never 0 (a one-vertex seam with no least reach): its own vertices then lie at 0 reaches, the rest at Infinity.
    reaches[s] = Math.max(minReach, (reach * span) / 2, Number.MIN_VALUE);
    distance.fill(Infinity);
    const limit = within * reaches[s];
    for (const v of seam) {
      distance[v] = 0;
      queue.push(v, 0);
    }
    spreadEdgeDistances(vertices, starts, others, distance, queue, limit);
    for (let i = 0; i < bandVertices.length; i++) relativeDistance[s * bandVertices.length + i] = distance[bandVertices[i]] / reaches[s];
  }
  return { pairs: Int32Array.from(pairs), reach: reaches, bandVertices: Int32Array.from(bandVertices), relativeDistance };
}

