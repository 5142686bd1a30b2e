import type { ChordalAxis } from '../types.ts';
import { lengthOutside } from '../math/outlineSegments.ts';

/** Most splits this adds to one branch. */
const MAX_SPLITS = 4;

/**
 * Adds bend splits where a straight bone would leave the shape, so that every bone stays inside the picture's
 * outline: a bone from a pelvis along a skirt's hem and down a thin leg, drawn as one chord, crosses the gap
 * between the legs. Bend detection (`findBends`) measures deviation in local widths, and along a wide hem the
 * width is large, so such a bend can pass unnoticed; a bone outside the shape is never right, whatever the widths.
 *
 * Each bone of the branch (between consecutive joints: the branch's two node joints and the existing splits) is
 * tested; one whose chord runs outside the outline for more than max(2 px, 5 % of its length) is split, Douglas–
 * Peucker fashion, at the axis point farthest from its chord, and the halves are tested again (at most
 * `MAX_SPLITS` new splits per branch).
 * @param axis The chordal axis (image pixels).
 * @param path Axis vertex ids of the branch, node to node.
 * @param splits Ascending indices into `path` of its bend joints (updated in place, kept ascending).
 * @param first The first node's joint `[x, y]`, image pixels (may differ from its axis point).
 * @param last The last node's joint `[x, y]`, image pixels.
 * @param outline The outline's segments (`outlineSegments`), image pixels.
 * @example splitBonesLeavingShape(axis, path, splits, [120, 80], [40, 300], outlineSegments(rig.mesh))
 */
export function splitBonesLeavingShape(
  axis: ChordalAxis,
  path: readonly number[],
  splits: number[],
  first: readonly [number, number],
  last: readonly [number, number],
  outline: Float64Array,
): void {
  const end = path.length - 1;
  const at = (i: number): readonly [number, number] => (i === 0 ? first : i === end ? last : [axis.vertices[2 * path[i]], axis.vertices[2 * path[i] + 1]]);
  for (let added = 0; added < MAX_SPLITS; ) {
    const joints = [0, ...splits, end];
    let split = -1;
    for (let j = 0; j + 1 < joints.length && split < 0; j++) {
      const [lo, hi] = [joints[j], joints[j + 1]];
      if (hi - lo < 2) continue;
      const [ax, ay] = at(lo);
      const [bx, by] = at(hi);
      const chord = Math.hypot(bx - ax, by - ay);
      if (lengthOutside(outline, ax, ay, bx, by) <= Math.max(2, 0.05 * chord)) continue;
      split = farthestFromChord(axis, path, lo, hi, ax, ay, bx, by);
    }
    if (split < 0) return;
    splits.push(split);
    splits.sort((p, q) => p - q);
    added++;
  }
}

/** The index in (lo, hi) of the path point farthest from the chord from (ax, ay) to (bx, by). */
function farthestFromChord(axis: ChordalAxis, path: readonly number[], lo: number, hi: number, ax: number, ay: number, bx: number, by: number): number {
  const cx = bx - ax;
  const cy = by - ay;
  const chord = Math.hypot(cx, cy);
  let best = lo + 1;
  let bestDistance = -1;
  for (let i = lo + 1; i < hi; i++) {
    const x = axis.vertices[2 * path[i]] - ax;
    const y = axis.vertices[2 * path[i] + 1] - ay;
    const distance = chord > 0 ? Math.abs(cx * y - cy * x) / chord : Math.hypot(x, y);
    if (distance > bestDistance) {
      best = i;
      bestDistance = distance;
    }
  }
  return best;
}
