import type { ChordalAxis } from '../types.ts';

/** A run of the chordal axis between two nodes (axis vertices whose degree is not 2). Mutable working data. */
export interface Branch {
  /** Axis vertex ids from one node to the other, both included; `path[0] === path[path.length - 1]` for a loop. */
  path: number[];
  /** False once pruned, or once merged into a longer branch. */
  alive: boolean;
}

/** The axis cut into branches: the working graph of skeleton building. */
export interface AxisBranches {
  /** Per axis vertex: its degree in the axis graph (self-edges and repeated edges ignored). */
  readonly degree: Int32Array;
  /** Per axis vertex: 1 when it belongs to the kept (largest) connected component, else 0. */
  readonly kept: Uint8Array;
  /** How many axis vertices the kept component has (0 for an empty axis). */
  readonly keptCount: number;
  /** Any vertex of the kept component (-1 for an empty axis). */
  readonly seed: number;
  /** The branches of the kept component: every edge of the component lies on exactly one. */
  readonly branches: Branch[];
}

/**
 * Cuts the largest connected component of the chordal axis into branches between its nodes.
 *
 * Nodes are the vertices of degree 1 (ends) and of degree >= 3 (branch points); every other vertex is a
 * path point. A component that is a closed ring of path points (the axis around a hole with nothing attached)
 * gets its lowest vertex id as a node so that the ring becomes one loop branch. The axis of one piece is
 * connected; should it not be, only the component with the most vertices is kept (the rest is a speck).
 *
 * @param axis The chordal axis (`vertices` `[x0, y0, ...]` image pixels, `edges` pairs of vertex ids).
 * @returns Degrees, the kept component and its branches.
 * @example const { branches } = traceBranches(axis); branches[0].path // [3, 4, 5, 9]
 */
export function traceBranches(axis: ChordalAxis): AxisBranches {
  const vertexCount = axis.vertices.length >> 1;
  const { degree, offsets, neighbors, edgeIds } = adjacency(vertexCount, axis.edges);
  const { kept, keptCount, seed } = largestComponent(vertexCount, offsets, neighbors);
  const branches: Branch[] = [];
  if (keptCount === 0) return { degree, kept, keptCount, seed, branches };
  const isNode = new Uint8Array(vertexCount);
  let nodeCount = 0;
  for (let v = 0; v < vertexCount; v++) {
    if (kept[v] && degree[v] !== 2) {
      isNode[v] = 1;
      nodeCount++;
    }
  }
  if (nodeCount === 0) isNode[seed] = 1;
  const usedEdge = new Uint8Array(axis.edges.length >> 1);
  for (let u = 0; u < vertexCount; u++) {
    if (!isNode[u]) continue;
    for (let s = offsets[u]; s < offsets[u + 1]; s++) {
      if (usedEdge[edgeIds[s]]) continue;
      branches.push({ path: walk(u, s, isNode, offsets, neighbors, edgeIds, usedEdge), alive: true });
    }
  }
  return { degree, kept, keptCount, seed, branches };
}

/** Follows path points from node `start` out through adjacency slot `slot` until the next node. */
function walk(
  start: number,
  slot: number,
  isNode: Uint8Array,
  offsets: Int32Array,
  neighbors: Int32Array,
  edgeIds: Int32Array,
  usedEdge: Uint8Array,
): number[] {
  const path = [start];
  let previousEdge = edgeIds[slot];
  let current = neighbors[slot];
  usedEdge[previousEdge] = 1;
  path.push(current);
  while (!isNode[current]) {
    let next = -1;
    for (let s = offsets[current]; s < offsets[current + 1]; s++) {
      if (edgeIds[s] === previousEdge) continue;
      next = s;
      break;
    }
    if (next < 0) break; // cannot happen for degree 2; guards malformed input
    previousEdge = edgeIds[next];
    usedEdge[previousEdge] = 1;
    current = neighbors[next];
    path.push(current);
  }
  return path;
}

/** CSR adjacency of the axis graph, skipping self-edges, out-of-range ids and repeats of an edge. */
function adjacency(vertexCount: number, edges: Uint32Array) {
  const edgeCount = edges.length >> 1;
  const skip = new Uint8Array(edgeCount);
  for (let e = 0; e < edgeCount; e++) {
    const i = edges[2 * e];
    const j = edges[2 * e + 1];
    if (i === j || i >= vertexCount || j >= vertexCount) skip[e] = 1;
  }
  let csr = buildCsr(vertexCount, edges, skip);
  // A repeated edge would make a two-edge cycle: keep its first copy (neighbour lists are short).
  let repeats = 0;
  for (let v = 0; v < vertexCount; v++) {
    for (let s = csr.offsets[v]; s < csr.offsets[v + 1]; s++) {
      for (let r = csr.offsets[v]; r < s; r++) {
        if (csr.neighbors[r] !== csr.neighbors[s] || skip[csr.edgeIds[s]]) continue;
        skip[Math.max(csr.edgeIds[r], csr.edgeIds[s])] = 1;
        repeats++;
      }
    }
  }
  if (repeats > 0) csr = buildCsr(vertexCount, edges, skip);
  return csr;
}

function buildCsr(vertexCount: number, edges: Uint32Array, skip: Uint8Array) {
  const edgeCount = edges.length >> 1;
  const degree = new Int32Array(vertexCount);
  for (let e = 0; e < edgeCount; e++) {
    if (skip[e]) continue;
    degree[edges[2 * e]]++;
    degree[edges[2 * e + 1]]++;
  }
  const offsets = new Int32Array(vertexCount + 1);
  for (let v = 0; v < vertexCount; v++) offsets[v + 1] = offsets[v] + degree[v];
  const fill = offsets.slice(0, vertexCount);
  const neighbors = new Int32Array(offsets[vertexCount]);
  const edgeIds = new Int32Array(offsets[vertexCount]);
  for (let e = 0; e < edgeCount; e++) {
    if (skip[e]) continue;
    const i = edges[2 * e];
    const j = edges[2 * e + 1];
    neighbors[fill[i]] = j;
    edgeIds[fill[i]++] = e;
    neighbors[fill[j]] = i;
    edgeIds[fill[j]++] = e;
  }
  return { degree, offsets, neighbors, edgeIds };
}

/** Marks the connected component with the most vertices (the first such on ties). */
function largestComponent(vertexCount: number, offsets: Int32Array, neighbors: Int32Array) {
  const label = new Int32Array(vertexCount).fill(-1);
  const stack = new Int32Array(vertexCount);
  let best = -1;
  let bestSize = 0;
  let seed = -1;
  for (let start = 0, component = 0; start < vertexCount; start++) {
    if (label[start] >= 0) continue;
    let top = 0;
    let size = 0;
    stack[top++] = start;
    label[start] = component;
    while (top > 0) {
      const v = stack[--top];
      size++;
      for (let s = offsets[v]; s < offsets[v + 1]; s++) {
        const w = neighbors[s];
        if (label[w] >= 0) continue;
        label[w] = component;
        stack[top++] = w;
      }
    }
    if (size > bestSize) {
      bestSize = size;
      best = component;
      seed = start;
    }
    component++;
  }
  const kept = new Uint8Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) if (label[v] === best) kept[v] = 1;
  return { kept, keptCount: bestSize, seed };
}
