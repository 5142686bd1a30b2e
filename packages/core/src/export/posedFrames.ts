import type { Animation } from '../animate/Animation.ts';
import type { Puppet } from '../animate/buildPuppet.ts';
import { frameTimes } from '../animate/frameTimes.ts';
import { poseAnimation } from '../animate/poseAnimation.ts';
import { prepareKeyedPins } from '../animate/prepareKeyedPins.ts';
import { sampleAnimation } from '../animate/sampleAnimation.ts';

/** Every frame of an animation posed, ready to render. */
export interface PosedFrames {
  /** Frame times in seconds (`frameTimes`). */
  readonly times: readonly number[];
  /** Per frame, the posed mesh vertices `[x0, y0, ...]`, image pixels. */
  readonly vertices: readonly Float64Array[];
  /** Per frame, the rest mesh under the figure's own transform only: what counts as "not moved" when layering. */
  readonly references: readonly Float64Array[];
  /** `[minX, minY, maxX, maxY]` over all frames, image pixels, grown by the 2 px skirt the renderer draws. */
  readonly bounds: readonly [number, number, number, number];
}

/**
 * Poses a puppet at every frame time of an animation (`poseAnimation`: FK, keyed IK targets within the puppet's
 * limits, keyed ARAP pins, skinning; no pixels), and the box they cover.
 * @param puppet From `buildPuppet`.
 * @param animation Over the puppet's bones.
 * @returns Times, posed vertices, layering references and bounds.
 * @throws HoneError `BAD_ARGUMENT` when the animation's bone count is not the puppet's, or its pins cannot hold
 *   the mesh (`prepareKeyedPins`).
 * @example const frames = posedFrames(puppet, animation); fitLayout(frames.bounds)
 */
export function posedFrames(puppet: Puppet, animation: Animation): PosedFrames {
  const times = frameTimes(animation);
  const rest = puppet.mesh.vertices;
  const vertices: Float64Array[] = [];
  const references: Float64Array[] = [];
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const pins = prepareKeyedPins(puppet.mesh, animation);
  for (const t of times) {
    const posed = poseAnimation(puppet, animation, t, pins).vertices;
    const m = sampleAnimation(animation, t).root;
    const reference = new Float64Array(rest.length);
    for (let i = 0; i < rest.length; i += 2) {
      reference[i] = m[0] * rest[i] + m[2] * rest[i + 1] + m[4];
      reference[i + 1] = m[1] * rest[i] + m[3] * rest[i + 1] + m[5];
      minX = Math.min(minX, posed[i]);
      maxX = Math.max(maxX, posed[i]);
      minY = Math.min(minY, posed[i + 1]);
      maxY = Math.max(maxY, posed[i + 1]);
    }
    vertices.push(posed);
    references.push(reference);
  }
  const skirt = 2;
  return { times, vertices, references, bounds: [minX - skirt, minY - skirt, maxX + skirt, maxY + skirt] };
}
