/** The depth order of a rig's parts (cut parts in front by default), kept per contour-CDT triangle. */
import type { RigData } from '../model/types.ts';
import { defaultLayers } from '../tools/cut/cutActions.ts';
import { changedLayers, type SavedLayer } from '../project/projectExtras.ts';

/** A depth per contour-CDT triangle of `rig.mesh` (higher: in front). */
export interface PartDepth {
  readonly rig: RigData;
  readonly layers: Int32Array;
}

/** `depth` when it is for `rig`'s mesh (rigs that share the mesh, after skeleton edits or an attached piece, keep the order), else the default order. */
export function partDepthFor(depth: PartDepth | null, rig: RigData): PartDepth {
  return depth?.rig.mesh === rig.mesh ? depth : { rig, layers: defaultLayers(rig) };
}

/** The depths of `depth` that differ from the default on `rig` (`[x, y, layer]` per triangle), to replay on a rebuilt rig; none when `depth` is for another mesh. */
export function changedDepth(rig: RigData | null | undefined, depth: PartDepth | null): SavedLayer[] {
  return rig && depth?.rig.mesh === rig.mesh ? changedLayers(rig, depth.layers) : [];
}
