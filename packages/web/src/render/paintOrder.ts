import { rankMovedTriangles } from '../../../core/src/render/rankMovedTriangles.ts';

/** Displacement buckets per layer: 0 for still, then quarter pixels up to 1024 px (farther ties). */
const BUCKETS = 4096;

/** Reusable arrays of {@link paintOrder} for one mesh (see `paintScratch`). */
export interface PaintScratch {
  readonly displacement: Float64Array;
  readonly keys: Uint32Array;
  readonly order: Uint32Array;
  starts: Uint32Array;
}

/** Scratch for painting a mesh of `triangleCount` triangles every frame. */
export function paintScratch(triangleCount: number): PaintScratch {
  return { displacement: new Float64Array(triangleCount), keys: new Uint32Array(triangleCount), order: new Uint32Array(triangleCount), starts: new Uint32Array(BUCKETS + 1) };
}

/**
 * The posed mesh's triangles in painting order (drawn later = on top), the order the export draws them in
 * (`renderFrame`, `rankMovedTriangles`): ascending depth layer; within a layer the still triangles (no corner more
 * than `MOVED_DISTANCE` off its reference place), then the moved ones by ascending displacement of their farthest
 * corner (to a quarter pixel), so a limb turned across the body goes over what barely moved; ties in mesh order.
 * Before, the editor drew in mesh order alone, which could disagree with the export (char3's leg turned across its
 * body: 9 of its 49 ink vertices showed). Run every frame, so a counting sort over scratch arrays: a comparison sort
 * of 4.4k triangles took 0.5 ms.
 * @param layerOf Per mesh triangle, its depth layer (`triangleLayers`, renumbered by `rankLayers`): integers, a few distinct.
 * @param reference Positions that count as not moved `[x0, y0, ...]`, image pixels: the rest mesh under the figure's own transform.
 * @param posed Posed positions, same layout.
 * @param triangles 3 vertex ids per triangle.
 * @param scratch Optional `paintScratch` for this mesh: then its `order` is returned (valid until the next call).
 * @returns Triangle ids in painting order.
 */
export function paintOrder(layerOf: Int32Array, reference: Float64Array, posed: Float64Array, triangles: Uint32Array, scratch: PaintScratch = paintScratch(layerOf.length)): Uint32Array {
  const count = layerOf.length;
  const { keys, order } = scratch;
  const displacement = rankMovedTriangles(reference, posed, triangles, scratch.displacement);
  let low = 0;
  let high = 0;
  for (let t = 0; t < count; t++) {
    if (layerOf[t] < low) low = layerOf[t];
    if (layerOf[t] > high) high = layerOf[t];
  }
  const size = (high - low + 1) * BUCKETS + 1;
  if (scratch.starts.length < size) scratch.starts = new Uint32Array(size);
  const starts = scratch.starts;
  starts.fill(0, 0, size);
  for (let t = 0; t < count; t++) {
    const key = (layerOf[t] - low) * BUCKETS + Math.min(BUCKETS - 1, Math.ceil(displacement[t] * 4));
    keys[t] = key;
    starts[key + 1]++;
  }
  for (let k = 1; k < size; k++) starts[k] += starts[k - 1];
  for (let t = 0; t < count; t++) order[starts[keys[t]]++] = t; // in mesh order within a bucket: stable
  return order;
}

/**
 * Depth layers renumbered 0, 1, … in their order, so that `paintOrder`'s buckets grow with the count of distinct
 * layers, not with their span (Bring to front pressed again and again raises a part's layer each time).
 * @param layerOf Per triangle, its layer (any integers).
 * @returns Per triangle, the rank of its layer among the distinct layers (a new array).
 */
export function rankLayers(layerOf: Int32Array): Int32Array {
  const distinct = [...new Set(layerOf)].sort((a, b) => a - b);
  const rank = new Map(distinct.map((layer, i) => [layer, i]));
  return Int32Array.from(layerOf, (layer) => rank.get(layer)!);
}

/**
 * `rest` under the 2×3 affine `root` (canvas `setTransform` layout: x' = a·x + c·y + e, y' = b·x + d·y + f).
 * @param rest Positions `[x0, y0, ...]`, image pixels.
 * @param root 6 numbers, or undefined for the identity (then `rest` itself is returned).
 * @param out Optional result of `rest.length`.
 * @returns The transformed positions.
 */
export function underRoot(rest: Float64Array, root: ArrayLike<number> | undefined, out: Float64Array = new Float64Array(rest.length)): Float64Array {
  if (!root) return rest;
  for (let i = 0; i < rest.length; i += 2) {
    out[i] = root[0] * rest[i] + root[2] * rest[i + 1] + root[4];
    out[i + 1] = root[1] * rest[i] + root[3] * rest[i + 1] + root[5];
  }
  return out;
}
