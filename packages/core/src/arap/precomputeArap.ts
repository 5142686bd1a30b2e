import { HoneError, isHoneError } from '../errors.ts';
import type { LDLTFactor, LDLTHermitianFactor } from '../solve/LDLTFactor.ts';
import { numericLDLTAlongside } from '../solve/numericLDLTAlongside.ts';
import { symbolicLDLT } from '../solve/symbolicLDLT.ts';
import type { TriMesh } from '../types.ts';
import type { ArapPrecomputation, PinCoupling } from './ArapPrecomputation.ts';
import { buildArapSystems } from './buildArapSystems.ts';

/**
 * Builds and factors the two linear systems of ARAP shape manipulation (Igarashi, Moscovich & Hughes 2005)
 * for a mesh and a set of pinned vertices: run it on pointer-down, then `solveArap` every frame.
 *
 * The pins are hard constraints (the paper's elimination of constrained variables). Step 1's matrix is
 * factored as an n×n Hermitian LDLᴴ (complex x + iy per vertex), step 2's as a real LDLᵀ; both share one
 * approximate-minimum-degree ordering and symbolic analysis, since their patterns are the same. With `ordering`
 * (`orderArapVertices`, once per mesh) the free vertices are eliminated in its order and no ordering is computed
 * here: a pointer-down is then the symbolic and numeric factorisation alone. A handle the user grabs inside a
 * triangle is to be snapped to the nearest vertex by the caller.
 *
 * Special cases: with no pin, `solveArap` returns the rest shape; with one pin (on a connected mesh) it
 * translates the rest shape with the pin, which is the exact minimiser of both steps. A vertex in no
 * triangle stays at rest. Otherwise every connected piece of the mesh needs at least two pins.
 *
 * @param mesh The rest mesh: `vertices` `[x0, y0, ...]` in image pixels, `triangles` 3 ids each (`neighbors` unused).
 * @param pinnedVertices Distinct vertex ids of the pins; `solveArap` takes their targets in this order.
 * @param ordering Optional elimination order of every vertex of the mesh (`orderArapVertices` on its triangles):
 *   each vertex id once. Without it, approximate minimum degree on the free vertices' system.
 * @returns The precomputation (factors, rest data and scratch), a plain object of typed arrays.
 * @throws HoneError `BAD_ARGUMENT` for a pin or triangle id out of range, a repeated pin, non-finite
 *   vertices, a mesh piece with fewer than two pins, an `ordering` that is not every vertex once, or a degenerate
 *   mesh whose system is singular.
 * @example const pre = precomputeArap(mesh, Int32Array.of(12, 40, 7)); const moved = solveArap(pre, targets);
 */
export function precomputeArap(mesh: TriMesh, pinnedVertices: Int32Array, ordering?: Int32Array): ArapPrecomputation {
  const { vertices, triangles } = mesh;
  const n = vertices.length >> 1;
  checkMesh(vertices, triangles);
  const pinIndex = indexPins(pinnedVertices, n);
  if (ordering) checkOrdering(ordering, n);
  const { freeIndex, freeCount } = indexFree(n, triangles, pinIndex);
  const pinCount = pinnedVertices.length;
  if (pinCount > 0) checkPiecesPinned(n, triangles, pinIndex, pinCount);
  let similarityFactor: LDLTHermitianFactor | null = null;
  let rigidFactor: LDLTFactor | null = null;
  let similarityCoupling: PinCoupling = emptyCoupling();
  let rigidCoupling: PinCoupling = emptyCoupling();
  if (pinCount >= 2 && freeCount > 0) {
    const systems = buildArapSystems(vertices, triangles, freeIndex, pinIndex, freeCount);
    const symbolic = symbolicLDLT(systems.rigid, ordering ? freeOrder(ordering, freeIndex, freeCount) : undefined);
    try {
      const factors = numericLDLTAlongside(symbolic, systems.rigid, systems.similarity);
      rigidFactor = factors.real;
      similarityFactor = factors.hermitian;
    } catch (error) {
      if (!isHoneError(error)) throw error;
      throw new HoneError('BAD_ARGUMENT', `ARAP system is singular (degenerate triangles, or a piece joined to the rest only at a vertex): ${error.message}`);
    }
    similarityCoupling = systems.similarityCoupling;
    rigidCoupling = systems.rigidCoupling;
  }
  const { restCentred, restSpread } = restTriangles(vertices, triangles);
  return {
    vertexCount: n, triangles, rest: Float64Array.from(vertices), pinnedVertices: Int32Array.from(pinnedVertices), freeIndex, pinIndex,
    similarityFactor, rigidFactor, similarityCoupling, rigidCoupling, restCentred, restSpread,
    displacement: new Float64Array(2 * n), similarityRhs: new Float64Array(2 * freeCount),
    rotations: new Float64Array(2 * (triangles.length / 3)), rigidRhs: new Float64Array(2 * freeCount),
  };
}

function checkMesh(vertices: Float64Array, triangles: Uint32Array): void {
  const n = vertices.length >> 1;
  if (vertices.length % 2 !== 0 || triangles.length % 3 !== 0) throw new HoneError('BAD_ARGUMENT', 'mesh arrays are not whole points / triangles');
  for (let i = 0; i < vertices.length; i++) {
    if (!Number.isFinite(vertices[i])) throw new HoneError('BAD_ARGUMENT', `mesh vertex ${i >> 1} is not a finite point`);
  }
  for (let i = 0; i < triangles.length; i++) {
    if (triangles[i] >= n) throw new HoneError('BAD_ARGUMENT', `triangle ${Math.floor(i / 3)} names vertex ${triangles[i]}, the mesh has ${n}`);
  }
}

/** Per vertex, its index among the pins or −1; checks the pins once. */
function indexPins(pins: Int32Array, n: number): Int32Array {
  const pinIndex = new Int32Array(n).fill(-1);
  for (let k = 0; k < pins.length; k++) {
    const v = pins[k];
    if (!(v >= 0 && v < n)) throw new HoneError('BAD_ARGUMENT', `pin ${k} names vertex ${v}, the mesh has ${n}`);
    if (pinIndex[v] !== -1) throw new HoneError('BAD_ARGUMENT', `vertex ${v} is pinned twice`);
    pinIndex[v] = k;
  }
  return pinIndex;
}

/** Throws unless `ordering` holds each of the n vertex ids once. */
function checkOrdering(ordering: Int32Array, n: number): void {
  if (ordering.length !== n) throw new HoneError('BAD_ARGUMENT', `ordering holds ${ordering.length} vertex ids, the mesh has ${n} vertices`);
  const seen = new Uint8Array(n);
  for (let k = 0; k < n; k++) {
    const v = ordering[k];
    if (!(v >= 0 && v < n) || seen[v]) throw new HoneError('BAD_ARGUMENT', `ordering names vertex ${v} ${seen[v] ? 'twice' : 'outside the mesh'} (at ${k})`);
    seen[v] = 1;
  }
}

/** The free vertices' elimination order (indices into the free numbering), in `ordering`'s order. */
function freeOrder(ordering: Int32Array, freeIndex: Int32Array, freeCount: number): Int32Array {
  const out = new Int32Array(freeCount);
  let k = 0;
  for (let i = 0; i < ordering.length; i++) if (freeIndex[ordering[i]] >= 0) out[k++] = freeIndex[ordering[i]];
  return out;
}

/** Numbers the vertices that are solved for: in some triangle and not pinned. */
function indexFree(n: number, triangles: Uint32Array, pinIndex: Int32Array): { freeIndex: Int32Array; freeCount: number } {
  const used = new Uint8Array(n);
  for (let i = 0; i < triangles.length; i++) used[triangles[i]] = 1;
  const freeIndex = new Int32Array(n).fill(-1);
  let freeCount = 0;
  for (let v = 0; v < n; v++) if (used[v] && pinIndex[v] === -1) freeIndex[v] = freeCount++;
  return { freeIndex, freeCount };
}

/** Throws unless every connected piece holds two pins (or the whole mesh is one piece with one pin). */
function checkPiecesPinned(n: number, triangles: Uint32Array, pinIndex: Int32Array, pinCount: number): void {
  const root = Int32Array.from({ length: n }, (_, i) => i);
  const find = (i: number): number => {
    while (root[i] !== i) i = root[i] = root[root[i]];
    return i;
  };
  for (let i = 0; i < triangles.length; i += 3) {
    const a = find(triangles[i]);
    root[find(triangles[i + 1])] = a;
    root[find(triangles[i + 2])] = find(a);
  }
  const pinsIn = new Int32Array(n);
  for (let v = 0; v < n; v++) if (pinIndex[v] >= 0) pinsIn[find(v)]++;
  const used = new Uint8Array(n);
  for (let i = 0; i < triangles.length; i++) used[triangles[i]] = 1;
  let pieces = 0;
  for (let v = 0; v < n; v++) if (used[v] && find(v) === v) pieces++;
  if (pinCount === 1 && pieces <= 1) return;
  for (let v = 0; v < n; v++) {
    if (used[v] && pinsIn[find(v)] < 2) {
      throw new HoneError('BAD_ARGUMENT', `the mesh piece holding vertex ${v} has ${pinsIn[find(v)]} pin(s); ARAP needs two per piece`);
    }
  }
}

/** Per triangle, its rest corners about their centroid and their spread Σ|p − centroid|², for step 2's fits. */
function restTriangles(vertices: Float64Array, triangles: Uint32Array): { restCentred: Float64Array; restSpread: Float64Array } {
  const count = triangles.length / 3;
  const restCentred = new Float64Array(6 * count);
  const restSpread = new Float64Array(count);
  for (let t = 0; t < count; t++) {
    const a = triangles[3 * t];
    const b = triangles[3 * t + 1];
    const c = triangles[3 * t + 2];
    const cx = (vertices[2 * a] + vertices[2 * b] + vertices[2 * c]) / 3;
    const cy = (vertices[2 * a + 1] + vertices[2 * b + 1] + vertices[2 * c + 1]) / 3;
    let spread = 0;
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * t + k];
      const x = vertices[2 * v] - cx;
      const y = vertices[2 * v + 1] - cy;
      restCentred[6 * t + 2 * k] = x;
      restCentred[6 * t + 2 * k + 1] = y;
      spread += x * x + y * y;
    }
    restSpread[t] = spread;
  }
  return { restCentred, restSpread };
}

function emptyCoupling(): PinCoupling {
  return { free: new Int32Array(0), pin: new Int32Array(0), real: new Float64Array(0), imaginary: new Float64Array(0) };
}
