import type { TriMesh } from '../types.ts';
import type { ArapPrecomputation } from '../arap/ArapPrecomputation.ts';
import { precomputeArap } from '../arap/precomputeArap.ts';
import { nearestVertex } from '../math/nearestVertex.ts';
import type { Animation } from './Animation.ts';

/** An animation's ARAP pins bound to one mesh: which vertex each pin holds and the factored ARAP system. */
export interface KeyedPins {
  /** Pin track ids (`Animation.pins[].id`), in the order of `vertices`. */
  readonly ids: Int32Array;
  /** Per pin, the mesh vertex it holds (the one nearest its anchor); distinct. */
  readonly vertices: Int32Array;
  /** `precomputeArap` of the mesh's REST shape with these vertices pinned. */
  readonly arap: ArapPrecomputation;
}

/**
 * Binds an animation's ARAP pin tracks to a mesh, once per animation and mesh: each pin with an anchor and keys
 * holds the vertex nearest its anchor (two pins on one vertex: the first keeps it), and the rest shape's ARAP
 * system is factored for that set, so a frame is one `solveArap` (see `sculptKeyedPins`).
 * @param mesh The rest mesh that deforms (image pixels), e.g. a puppet's `mesh`.
 * @param animation Its `pins` tracks are read.
 * @returns The binding, or null when the animation has no usable pin track.
 * @throws HoneError `BAD_ARGUMENT` from `precomputeArap` (e.g. a piece of the mesh with fewer than two pins).
 * @example const pins = prepareKeyedPins(puppet.mesh, animation)
 */
export function prepareKeyedPins(mesh: TriMesh, animation: Animation): KeyedPins | null {
  const ids: number[] = [];
  const vertices: number[] = [];
  for (const track of animation.pins) {
    if (!track.anchor || track.keys.length === 0) continue;
    const v = nearestVertex(mesh.vertices, track.anchor[0], track.anchor[1]);
    if (v < 0 || vertices.includes(v)) continue;
    ids.push(track.id);
    vertices.push(v);
  }
  if (vertices.length === 0) return null;
  const held = Int32Array.from(vertices);
  return { ids: Int32Array.from(ids), vertices: held, arap: precomputeArap(mesh, held) };
}
