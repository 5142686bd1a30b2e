import type { LDLTFactor, LDLTHermitianFactor } from '../solve/LDLTFactor.ts';

/**
 * Free-to-pinned couplings of a reduced system: entry t says that row `free[t]` (a free-vertex index) of the
 * full matrix holds `real[t] + i·imaginary[t]` in the column of pin `pin[t]`; used to move the pins'
 * displacements to the right-hand side. `imaginary` is all zero for the real (step 2) system.
 */
export interface PinCoupling {
  readonly free: Int32Array;
  readonly pin: Int32Array;
  readonly real: Float64Array;
  readonly imaginary: Float64Array;
}

/**
 * Everything `solveArap` needs for one set of pins on one mesh: the two factored systems of Igarashi,
 * Moscovich & Hughes 2005 (step 1 "similarity" as an n×n Hermitian system over the free vertices, step 2
 * "scale adjustment" as a real Laplacian over the same pattern), the per-triangle rest data, and scratch
 * vectors so that a frame allocates nothing. Built by `precomputeArap`; plain typed arrays throughout.
 */
export interface ArapPrecomputation {
  /** Number of mesh vertices. */
  readonly vertexCount: number;
  /** 3 vertex ids per triangle (the mesh's own array). */
  readonly triangles: Uint32Array;
  /** Rest positions `[x0, y0, ...]`, image pixels (a copy of the mesh's vertices). */
  readonly rest: Float64Array;
  /** The pinned vertex ids, in the order of `solveArap`'s `pinPositions`. */
  readonly pinnedVertices: Int32Array;
  /** Per vertex: its index among the free (solved-for) vertices, or −1 for a pinned vertex or one in no triangle. */
  readonly freeIndex: Int32Array;
  /** Per vertex: its index in `pinnedVertices`, or −1. */
  readonly pinIndex: Int32Array;
  /** Step 1 factor (L·D·Lᴴ of the free-free block of Igarashi's G, complex x + iy per vertex), or null with fewer than 2 pins. */
  readonly similarityFactor: LDLTHermitianFactor | null;
  /** Step 2 factor (free-free block of the edge Laplacian H, solved once for x and once for y), or null with fewer than 2 pins. */
  readonly rigidFactor: LDLTFactor | null;
  /** Step 1's G, free rows × pinned columns. */
  readonly similarityCoupling: PinCoupling;
  /** Step 2's H, free rows × pinned columns. */
  readonly rigidCoupling: PinCoupling;
  /** Per triangle, its rest corners minus their centroid: 6 numbers `[x0, y0, x1, y1, x2, y2]`, pixels. */
  readonly restCentred: Float64Array;
  /** Per triangle, Σ |rest corner − centroid|², pixels². */
  readonly restSpread: Float64Array;
  /** Scratch, 2 per vertex: the current displacement from rest. */
  readonly displacement: Float64Array;
  /** Scratch, 2 per free vertex: complex right-hand side and solution of step 1. */
  readonly similarityRhs: Float64Array;
  /** Scratch, 2 per triangle: cos and sin of each triangle's fitted rotation (step 2a). */
  readonly rotations: Float64Array;
  /** Scratch, 2 per free vertex: right-hand sides / solutions of step 2, x and y interleaved. */
  readonly rigidRhs: Float64Array;
}
