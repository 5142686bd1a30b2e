import { HoneError } from '../errors.ts';
import type { BoneTransforms } from '../types.ts';
import { solveArap } from '../arap/solveArap.ts';
import type { SkinWeights } from '../skin/computeSkinWeights.ts';
import { skinVertices } from '../skin/skinVertices.ts';
import type { PointTarget } from './Animation.ts';
import type { KeyedPins } from './prepareKeyedPins.ts';

/**
 * The sculpted rest shape that puts an animation's ARAP pins on their targets once skinned: each pin's target
 * (posed image pixels) is mapped back through its vertex's own skinning map under `transforms`, ARAP solves the
 * REST mesh with the pins there, and skinning that shape by `transforms` lands every pin on its target.
 *
 * Why ARAP on the rest shape and not on the posed one: the rest system is factored once per animation
 * (`prepareKeyedPins`) and a frame costs one solve; and the bones still carry the sculpted shape, as an
 * ARAP-bent arm turns with its shoulder in the editor. With the bones at rest it is plain ARAP of the pins.
 * A pin without a target in `targets` stays where its vertex is at rest (it holds that spot of the body).
 * @param pins From `prepareKeyedPins` for the mesh whose rest is `pins.arap.rest`.
 * @param targets The pose's pin targets (`Pose.pins`: id, x, y in image pixels).
 * @param weights Skinning weights of that mesh (4 slots per vertex).
 * @param transforms Per bone then the root, 6 numbers each (`poseSkeleton(...).transforms`).
 * @returns The sculpted rest `[x0, y0, ...]`, image pixels, one point per mesh vertex: skin it with `transforms`.
 * @throws HoneError `BAD_ARGUMENT` when the weights do not fit the mesh.
 * @example const rest = sculptKeyedPins(pins, pose.pins, puppet.weights, posed.transforms); skinVertices(rest, puppet.weights, posed.transforms)
 */
export function sculptKeyedPins(pins: KeyedPins, targets: readonly PointTarget[], weights: SkinWeights, transforms: BoneTransforms): Float64Array {
  const rest = pins.arap.rest;
  if (weights.bones.length !== 2 * rest.length) throw new HoneError('BAD_ARGUMENT', `skin weights hold ${weights.bones.length / 4} vertices, the mesh has ${rest.length / 2}`);
  const at = new Float64Array(2 * pins.vertices.length);
  for (let k = 0; k < pins.vertices.length; k++) {
    const v = pins.vertices[k];
    const target = targets.find((t) => t.id === pins.ids[k]);
    if (!target) {
      at[2 * k] = rest[2 * v];
      at[2 * k + 1] = rest[2 * v + 1];
      continue;
    }
    const back = unskinPoint(v, target.x, target.y, rest, weights, transforms);
    at[2 * k] = back[0];
    at[2 * k + 1] = back[1];
  }
  return solveArap(pins.arap, at);
}

/**
 * The rest point that vertex v's skinning map takes to (x, y). That map is affine for a given pose (linear blend:
 * the blended matrix; angle blend: a chain of turns about fixed pivots), so it is read off the images of the
 * vertex's rest point and its two unit neighbours, then inverted; a singular map keeps the rest point.
 */
function unskinPoint(v: number, x: number, y: number, rest: Float64Array, weights: SkinWeights, transforms: BoneTransforms): [number, number] {
  const px = rest[2 * v], py = rest[2 * v + 1];
  const slots = weights.bones.subarray(4 * v, 4 * v + 4);
  const shares = weights.weights.subarray(4 * v, 4 * v + 4);
  const three: SkinWeights = {
    ...weights,
    bones: Uint16Array.from([...slots, ...slots, ...slots]),
    weights: Float32Array.from([...shares, ...shares, ...shares]),
    labels: undefined,
  };
  const images = skinVertices(Float64Array.of(px, py, px + 1, py, px, py + 1), three, transforms);
  const a = images[2] - images[0], b = images[3] - images[1];
  const c = images[4] - images[0], d = images[5] - images[1];
  const det = a * d - b * c;
  if (!(Math.abs(det) > 1e-12)) return [px, py];
  const dx = x - images[0], dy = y - images[1];
  return [px + (d * dx - c * dy) / det, py + (-b * dx + a * dy) / det];
}
