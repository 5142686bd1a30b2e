import type { TriMesh } from '../types.ts';
import type { Circle } from './circumcircle.ts';
import type { OutlineLinks } from './linkOutline.ts';

/** Farthest the base's disc may lie from the corner's tip: 2.5 radii (a 47° corner; sharper wedges are parts). */
const MAX_REACH = 2.5;
/** Widest corner: 120° (a round tip's arcs read as straight sides at small scales, but meet at 140° or more). */
const MAX_ANGLE = (120 * Math.PI) / 180;
/** How far each side's line may lie from the disc's centre, off its radius: 15 %. */
const TANGENT_TOLERANCE = 0.15;
/** How far the tip may lie from where an inscribed disc puts it (r / sin(half the angle)), off that: 25 %. */
const INSCRIBED_TOLERANCE = 0.25;
/** Shortest straight side, in disc radii. */
const MIN_SIDE = 0.5;
/** How far past its tangent point one side must run on straight, in disc radii. */
const PAST_TANGENT = 0.1;
/** How far along the outline from the tip a side may start, in disc radii (a pixel corner's jag). */
const JAG_REACH = 0.25;
/** Longest side measured, in disc radii. */
const MAX_SIDE = 8;

/**
 * True when a terminal twig's tip is a corner of the body's own outline, not a part sticking out of it: the
 * disc of the twig's branch point is inscribed in the corner, and the body's outline runs straight on past
 * where the disc touches it. A triangle dress's hem corners, a V's apex, a cape's points.
 *
 * Why: the chordal axis sends a twig into every convex corner, along its bisector, from the disc that touches
 * both sides. A corner of 60–90° reaches 1.2–1.9 radii from that disc's centre and sticks out of it by 0.4–1
 * radius: as far as a stubby limb, so the reach and protrusion tests of `pruneBranches` keep it (triangle-dress
 * figures got 7 ends for 5 parts). What tells them apart is where the disc touches: a part (an arm, an ear, a
 * star's point) meets the body at concave turns of the outline, so the body's disc touches the body, not the
 * part's sides; a corner's sides are the body's outline, and the disc touches both.
 * The tests, all needed:
 * - each side, from the tip (or from a vertex up to `JAG_REACH` radii along the outline), is straight for at least
 *   `MIN_SIDE` radii (every vertex within max(1 px, 3 % of the run) of the line), and its line lies within
 *   `TANGENT_TOLERANCE` of one radius from the disc's centre;
 * - the sides meet at `MAX_ANGLE` or less, the tip lies within `MAX_REACH` radii of the branch point, and within
 *   `INSCRIBED_TOLERANCE` of where a disc inscribed in that angle puts it;
 * - at least one side runs straight past its tangent point by `PAST_TANGENT` radii: the body's outline carries
 *   on. A fat star's points fail here: their sides end at the notches, short of the centre disc's tangent points.
 *
 * Hand-written: no library does this; it is this project's addition to Teddy's pruning.
 * @param mesh The contour CDT (image pixels).
 * @param links Its outline links (`linkOutline`).
 * @param tip The outline vertex at the twig's tip (`findLimbTip`).
 * @param base The twig's branch point [x, y], image pixels.
 * @param disc The branch point's disc (its junction triangle's circumcircle, clipped to the outline), image pixels.
 * @example isBodyCorner(mesh, linkOutline(mesh), 57, [120, 96], { x: 121, y: 95, r: 33 }) // true: a hem corner
 */
export function isBodyCorner(mesh: TriMesh, links: OutlineLinks, tip: number, base: readonly [number, number], disc: Circle): boolean {
  const v = mesh.vertices;
  const [tx, ty] = [v[2 * tip], v[2 * tip + 1]];
  if (!(disc.r > 0) || Math.hypot(tx - base[0], ty - base[1]) > MAX_REACH * disc.r) return false;
  const sides = [side(v, tip, links.next, disc), side(v, tip, links.previous, disc)];
  if (sides.some((s) => s.length < MIN_SIDE * disc.r || Math.abs(s.offset - disc.r) > TANGENT_TOLERANCE * disc.r)) return false;
  if (!sides.some((s) => s.length >= s.tangent + PAST_TANGENT * disc.r)) return false;
  const angle = Math.acos(Math.max(-1, Math.min(1, sides[0].ux * sides[1].ux + sides[0].uy * sides[1].uy)));
  if (angle > MAX_ANGLE) return false;
  const inscribed = Math.hypot(tx - disc.x, ty - disc.y) * Math.sin(angle / 2);
  return Math.abs(inscribed - disc.r) <= INSCRIBED_TOLERANCE * disc.r;
}

/**
 * One side of the corner: the longest straight run starting at the tip or a vertex just beside it (following
 * `step`), with its length, the distance of its line from the disc's centre (`offset`), how far along it from its
 * start the disc touches (`tangent`), and the unit direction from the tip to its far end.
 */
function side(v: Float64Array, tip: number, step: Int32Array, disc: Circle) {
  let start = tip;
  let end = tip;
  let length = 0;
  let arc = 0;
  for (let s = tip; s >= 0 && arc <= JAG_REACH * disc.r; ) {
    const run = straightRun(v, s, step, MAX_SIDE * disc.r);
    if (run.length > length) [start, end, length] = [s, run.end, run.length];
    const n = step[s];
    if (n < 0 || n === tip) break;
    arc += Math.hypot(v[2 * n] - v[2 * s], v[2 * n + 1] - v[2 * s + 1]);
    s = n;
  }
  const [sx, sy] = [v[2 * start], v[2 * start + 1]];
  const l = length || 1;
  const [dx, dy] = [(v[2 * end] - sx) / l, (v[2 * end + 1] - sy) / l];
  const [ex, ey] = [v[2 * end] - v[2 * tip], v[2 * end + 1] - v[2 * tip + 1]];
  const reach = Math.hypot(ex, ey) || 1;
  return {
    length,
    offset: Math.abs((disc.x - sx) * dy - (disc.y - sy) * dx),
    tangent: (disc.x - sx) * dx + (disc.y - sy) * dy,
    ux: ex / reach,
    uy: ey / reach,
  };
}

/**
 * The straight run of the outline from vertex `from` following `step`: its farthest vertex such that every vertex
 * between lies within max(1 px, 3 % of the run) of the line to it, and the run's length, pixels.
 */
function straightRun(v: Float64Array, from: number, step: Int32Array, maxLength: number): { end: number; length: number } {
  const [fx, fy] = [v[2 * from], v[2 * from + 1]];
  const between: number[] = [];
  let end = from;
  let length = 0;
  let arc = 0;
  for (let previous = from, i = step[from]; i >= 0 && i !== from; previous = i, i = step[i]) {
    arc += Math.hypot(v[2 * i] - v[2 * previous], v[2 * i + 1] - v[2 * previous + 1]);
    if (arc > maxLength) break;
    const [dx, dy] = [v[2 * i] - fx, v[2 * i + 1] - fy];
    const d = Math.hypot(dx, dy);
    const tolerance = Math.max(1, 0.03 * d) * d;
    if (between.some((s) => Math.abs(dx * (v[2 * s + 1] - fy) - dy * (v[2 * s] - fx)) > tolerance)) break;
    end = i;
    length = d;
    between.push(i);
  }
  return { end, length };
}
