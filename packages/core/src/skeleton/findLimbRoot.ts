import type { ChordalAxis, TriMesh } from '../types.ts';
import { circumcircle } from './circumcircle.ts';

/**
 * Where a limb leaves the body: the index into `path` (axis vertex ids from the limb's branch point at index 0
 * towards its end) of its limb-root joint, or -1 when it has none.
 *
 * A limb's first bone starts at its branch point, which on real drawings sits deep in the chest or pelvis: the
 * centre of the largest disc of the torso. Teddy's own notion of where the junction ends is that disc, the
 * junction triangle's circumcircle (the empty circle through its three outline points). The limb root is the
 * last path point inside it, just before the axis leaves the torso's disc and runs along the limb: so the bone
 * from the branch point to the root lies wholly inside the disc (`computeSkinWeights` treats it as a connector,
 * whose turn gives way to the limb's), and the limb's own bone starts where the limb does. It is kept only when
 * the limb beyond it is long enough to turn about it: measured along the path in the limb's width where it leaves
 * the disc (the root's own chord still spans part of the torso), at least `separation` widths from the branch
 * point (the spacing rule of bend joints) and twice that to the next joint (`nextIndex`: the first bend split, or
 * the limb's end). Why twice: a smooth-skinned limb turns fully only from about 1.3 widths beyond its pivot (its
 * blend starts at the root chord's ends, half a width out, and needs a ratio of about 2.7 to fold nothing at a
 * quarter turn), so on a shorter limb, or a stubby one within the torso's disc, the root would make less of the
 * limb follow than the branch point does (measured on the shared characters: with one width, 9 of 63 limbs'
 * hands took less of the turn).
 * @param axis The chordal axis (image pixels; `vertexWidths` the local widths, `vertexTriangles` into `mesh`).
 * @param mesh The contour CDT the axis was built on (image pixels).
 * @param path Axis vertex ids from the branch point (index 0) along the limb.
 * @param nextIndex Index into `path` of the next joint after the branch point (> 0).
 * @param separation Least distance along the path from the branch point, in limb widths (twice that to the next joint).
 * @returns An index in (0, nextIndex), or -1.
 * @example findLimbRoot(axis, mesh, [12, 13, 14, 15, 16, 17, 18, 19], 7, 1) // 3
 */
export function findLimbRoot(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], nextIndex: number, separation: number): number {
  const triangle = axis.vertexTriangles[path[0]];
  if (nextIndex < 2 || !(triangle >= 0 && triangle < mesh.triangles.length / 3)) return -1;
  const circle = circumcircle(mesh, triangle);
  if (!circle) return -1;
  const p = axis.vertices;
  let arc = 0;
  let root = -1;
  let rootArc = 0;
  let inside = true;
  for (let i = 1; i <= nextIndex; i++) {
    const v = path[i];
    const previousArc = arc;
    arc += Math.hypot(p[2 * v] - p[2 * path[i - 1]], p[2 * v + 1] - p[2 * path[i - 1] + 1]);
    if (inside && i < nextIndex && Math.hypot(p[2 * v] - circle.x, p[2 * v + 1] - circle.y) > circle.r) {
      inside = false;
      root = i - 1;
      rootArc = previousArc;
    }
  }
  if (root < 1) return -1;
  // The limb's own width where it leaves the disc (the root's chord still spans part of the torso).
  const width = separation * axis.vertexWidths[path[root + 1]];
  return rootArc >= width && arc - rootArc >= TIP_SIDE * width ? root : -1;
}

/** The least distance from the root to the next joint, in `separation`s. */
const TIP_SIDE = 2;
