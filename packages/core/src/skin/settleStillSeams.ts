import type { BoneTransforms } from '../types.ts';
import type { SeamDistances } from './measureSeamDistances.ts';

/** Within this many reaches of a bent seam a band vertex keeps ARAP's place: the blend band at the joint. */
const BLEND_START = 1;
/** From this many reaches of every bent seam on, a band vertex goes exactly with its part (`measureSeamDistances` measures no farther). */
export const BLEND_END = 2;

/**
 * Moves the band vertices far from every seam that bends in this pose onto their own parts, after ARAP solved the
 * bands: each band vertex goes to a smoothstep blend of ARAP's place and its part's rigid place, by its distance from
 * the nearest bent seam (a seam whose two parts' transforms differ): ARAP's within `BLEND_START` reaches of it, its
 * part's from `BLEND_END` reaches on.
 *
 * Why: the bands are wide (so that a limb turned into the body bends a wide band instead of folding a narrow one),
 * and where a part is short its bands run into each other, so ARAP bent the next joint's band too: turning a forearm
 * bent the upper arm and the chest, more than 2 px beyond twice the elbow band's reach in 22 of the 126 limb turns at
 * ±90° of the shared characters, up to 15.6 px. Now nothing moves there, and the folds barely change.
 * @param seams From `measureSeamDistances` on the skin's mesh, labels and bands.
 * @param labels Per vertex, its bone id or -1 (the root's part, transform `boneCount`).
 * @param boneCount The hierarchy's bone count.
 * @param rest Rest positions `[x0, y0, ...]`, image pixels.
 * @param transforms Per bone, then the root, 6 numbers each (`poseSkeleton`).
 * @param posed ARAP's solve, same layout as `rest`: the band vertices are moved in place.
 * @param settled Optional, per mesh vertex: set to 1 for each band vertex put exactly on its part (at least
 *   `BLEND_END` reaches from every bent seam), 0 for the other band vertices; other vertices are left as they are.
 *   What `untangleTriangles` must then hold still, so that nothing beyond the blend band moves.
 * @example settleStillSeams(skin.seams, skin.labels, skin.boneCount, skin.arap.rest, transforms, solved)
 */
export function settleStillSeams(seams: SeamDistances, labels: Int32Array, boneCount: number, rest: Float64Array, transforms: BoneTransforms, posed: Float64Array, settled?: Uint8Array): void {
  const { pairs, bandVertices, relativeDistance } = seams;
  const bandCount = bandVertices.length;
  const bent: number[] = [];
  for (let s = 0; s < pairs.length >> 1; s++) {
    const a = 6 * (pairs[2 * s] >= 0 ? pairs[2 * s] : boneCount);
    const b = 6 * (pairs[2 * s + 1] >= 0 ? pairs[2 * s + 1] : boneCount);
    for (let i = 0; i < 6; i++) {
      if (transforms[a + i] !== transforms[b + i]) {
        bent.push(s);
        break;
      }
    }
  }
  for (let i = 0; i < bandCount; i++) {
    let nearest = Infinity;
    for (const s of bent) nearest = Math.min(nearest, relativeDistance[s * bandCount + i]);
    const v = bandVertices[i];
    if (settled) settled[v] = nearest >= BLEND_END ? 1 : 0;
    if (nearest <= BLEND_START) continue;
    const m = 6 * (labels[v] >= 0 ? labels[v] : boneCount);
    const x = rest[2 * v];
    const y = rest[2 * v + 1];
    const rigidX = transforms[m] * x + transforms[m + 2] * y + transforms[m + 4];
    const rigidY = transforms[m + 1] * x + transforms[m + 3] * y + transforms[m + 5];
    if (nearest >= BLEND_END) {
      posed[2 * v] = rigidX;
      posed[2 * v + 1] = rigidY;
      continue;
    }
    const t = (nearest - BLEND_START) / (BLEND_END - BLEND_START);
    const share = t * t * (3 - 2 * t);
    posed[2 * v] += share * (rigidX - posed[2 * v]);
    posed[2 * v + 1] += share * (rigidY - posed[2 * v + 1]);
  }
}
