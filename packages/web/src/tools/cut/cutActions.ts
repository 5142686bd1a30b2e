import type { RigData, Snapshot } from '../../model/types.ts';
import { enclosedByCuts } from '../../../../core/src/cuts/enclosedByCuts.ts';

/** The document's cut strokes: open polylines `[[x, y], ...]`, image pixels. */
export type Cuts = NonNullable<Snapshot['cuts']>;

/** The cuts with one more stroke `[x0, y0, ...]` appended (a new list; the old one is kept for undo). */
export function withCut(cuts: Snapshot['cuts'], points: Float64Array): Cuts {
  const line: [number, number][] = [];
  for (let i = 0; i + 1 < points.length; i += 2) line.push([Math.round(points[i] * 100) / 100, Math.round(points[i + 1] * 100) / 100]);
  return [...(cuts ?? []), line];
}

/** The cuts as the pipeline takes them: one `[x0, y0, ...]` Float64Array per stroke. */
export function cutArrays(cuts: Snapshot['cuts']): Float64Array[] {
  return (cuts ?? []).map((line) => Float64Array.from(line.flat()));
}

/** The default depth of a rig's contour-CDT triangles: 1 (in front) for those a cut outlines (`enclosedByCuts`), else 0. */
export function defaultLayers(rig: RigData): Int32Array {
  const enclosed = enclosedByCuts(rig.mesh, rig.cuts ?? []);
  return Int32Array.from(enclosed, (c) => (c > 0 ? 1 : 0));
}

/**
 * Moves a part (contour-CDT triangle ids) to the front (`+1`: above every other layer) or to the back (`-1`: below).
 * @returns New layers; `layers` is not changed.
 */
export function moveToLayer(layers: Int32Array, region: Uint32Array, direction: 1 | -1): Int32Array {
  const out = layers.slice();
  let top = -Infinity;
  let bottom = Infinity;
  const inRegion = new Uint8Array(layers.length);
  for (const t of region) inRegion[t] = 1;
  for (let t = 0; t < layers.length; t++) {
    if (inRegion[t]) continue;
    top = Math.max(top, layers[t]);
    bottom = Math.min(bottom, layers[t]);
  }
  if (!Number.isFinite(top)) return out;
  const level = direction > 0 ? top + 1 : bottom - 1;
  for (const t of region) out[t] = level;
  return out;
}
