import type { Contour } from '../types.ts';
import { signedArea } from '../math/polygonArea.ts';
import { segmentsIntersect } from '../math/segmentsIntersect.ts';

/** Largest contact hole, as a fraction of the outer polygon's area: 1 % (the shared sprites' are 0.14–0.49 %). */
const MAX_HOLE_AREA = 0.01;
/** More small holes than this in one piece are a pattern (lace, a net, a perforated shield), not contacts: none is opened. */
const MAX_CONTACTS = 8;
/**
 * A notch of the outer outline turns inwards by at least 25° (the shared sprites' contacts turn 40–55° at the default
 * detail, 31–38° at detail 0 and 0.25, where simplification blunts them; turned by an image editor, which blends the
 * edge, as little as 28°: soldier_walk1 and player_walk1 at 40°, which kept their holes at 30°).
 */
const MIN_NOTCH_TURN = (25 * Math.PI) / 180;
/** How far along the outline each way a vertex's turn is measured, pixels (a pixel step's jag is no notch). */
const TURN_REACH = 4;
/** Longest bridge, as a multiple of the hole's distance to the outer polygon (its nearest vertex, notch or not). */
const MAX_BRIDGE = 1.5;
/** Most bridges tried per hole, nearest first. */
const MAX_TRIES = 8;
/** Width of the opened bridge, pixels: the gap between its two sides (1 px left the deformation mesh slivers of 5°; 2 px, 16°). */
const BRIDGE_WIDTH = 2;

/** What {@link openContactHoles} did. */
export interface OpenedHoles {
  /** The outer polygon, with each opened hole joined to it by a thin bridge (the input itself when none is). */
  readonly polygon: Contour;
  /** The holes left as holes. */
  readonly holes: Contour[];
  /** Each bridge's centre line `[ox, oy, hx, hy]`, image pixels: from the outline's notch to the hole. */
  readonly bridges: Float64Array[];
}

/**
 * Opens each small hole where two parts of the character touch (a hand pressed against a leg or a head) into the
 * outline, by a thin bridge from the hole to the notch of the outline where the parts meet, so that the parts are
 * two limbs of a tree again and not one loop of the skeleton.
 *
 * Why: where two parts touch, the background between them is left as a small hole, and Teddy's chordal axis
 * goes round it: the hand is then a bend joint on a loop, not the end of its arm (3 of the 12 shared sprites
 * lost an end joint so). Filling the hole instead fuses the parts. Two convex parts that touch make a notch of
 * the outer outline where their outlines meet; the contact lies between that notch and the hole.
 * A hole is opened when:
 * - its area is at most `MAX_HOLE_AREA` of the outer polygon's (a ring's hole, an arm on the hip, stay holes), and
 *   the piece has at most `MAX_CONTACTS` such small holes (more are a pattern);
 * - a notch of the input outline (a vertex whose outline turns inwards by `MIN_NOTCH_TURN` or more, measured over
 *   `TURN_REACH` pixels each way; each notch serves one hole, and a bridge's own mouth is none) lies within
 *   `MAX_BRIDGE` times the hole's distance to the outer polygon of a hole vertex: the notch is about as near the
 *   hole as the outline is anywhere (the contact is where the parts meet; an eye's hole lies nearer the head's rim
 *   than the neck's notch); the nearest such pair is the bridge (of the `MAX_TRIES` nearest, the first that fits);
 * - the bridge's two sides cross no edge of any ring.
 * The bridge is `BRIDGE_WIDTH` wide: its notch vertex and hole vertex are each split in two, half the width to
 * either side of it, and the polygon runs from the notch to the hole, round the hole, and back. Moving the two
 * vertices shifts the outline next to them by up to half the width over one edge each way: a pixel on the pipeline's
 * evenly resampled polygons. (Cutting the copies out along the outline instead keeps it exactly, but leaves them a
 * fraction of a pixel from the next vertex on a small hole: deformation-mesh slivers of 2°.)
 *
 * Hand-written: no library does this; it is this project's addition to the paper, which ignores holes.
 * @param polygon The simplified outer polygon (`[x0, y0, ...]`, image pixels, positive `signedArea`).
 * @param holes The simplified holes (negative `signedArea`), none sharing a point with the polygon.
 * @param obstacles Other rings no bridge may cross (the thin holes of floating cuts). Default none.
 * @returns The joined polygon, the holes kept and the bridges made.
 * @example openContactHoles(polygon, holes).holes.length // one fewer per hole between touching parts
 */
export function openContactHoles(polygon: Contour, holes: readonly Contour[], obstacles: readonly Contour[] = []): OpenedHoles {
  const area = signedArea(polygon.points);
  const small = holes.map((h) => Math.abs(signedArea(h.points)) <= MAX_HOLE_AREA * area);
  const count = small.filter(Boolean).length;
  if (count === 0 || count > MAX_CONTACTS) return { polygon, holes: [...holes], bridges: [] };
  let outer = polygon.points;
  const n = outer.length >> 1;
  let notches = new Uint8Array(n);
  for (let i = 0; i < n; i++) notches[i] = turnAt(outer, i) <= -MIN_NOTCH_TURN ? 1 : 0;
  const kept: Contour[] = [];
  const bridges: Float64Array[] = [];
  for (let k = 0; k < holes.length; k++) {
    const others = [...kept, ...holes.slice(k + 1), ...obstacles].map((h) => h.points);
    const joined = small[k] ? bridgeHole(outer, notches, holes[k].points, others) : null;
    if (joined === null) {
      kept.push(holes[k]);
      continue;
    }
    outer = joined.points;
    notches = joined.notches;
    bridges.push(joined.bridge);
  }
  return { polygon: bridges.length ? { points: outer } : polygon, holes: kept, bridges };
}

/** The outer ring joined to the hole by the shortest bridge from a notch, with its notch flags; null when there is none. */
function bridgeHole(outer: Float64Array, notches: Uint8Array, whole: Float64Array, others: readonly Float64Array[]) {
  const n = outer.length >> 1;
  const distance = (i: number, j: number) => Math.hypot(outer[2 * i] - whole[2 * j], outer[2 * i + 1] - whole[2 * j + 1]);
  let nearest = Infinity;
  for (let i = 0; i < n; i++) for (let j = 0; j < whole.length >> 1; j++) nearest = Math.min(nearest, distance(i, j));
  const pairs: [number, number, number][] = [];
  for (let i = 0; i < n; i++) {
    if (!notches[i]) continue;
    for (let j = 0; j < whole.length >> 1; j++) {
      const d = distance(i, j);
      if (d <= MAX_BRIDGE * nearest) pairs.push([d, i, j]);
    }
  }
  pairs.sort((p, q) => p[0] - q[0]);
  for (const [, i, nearestOnHole] of pairs.slice(0, MAX_TRIES)) {
    // The hole from the bridge's vertex on, without the vertices closer to it than the bridge is wide (see `thinAround`).
    const { ring: hole, m } = thinAround(whole, nearestOnHole);
    const j = 0;
    for (const side of [1, -1]) {
      const sides = bridgeSides(outer, i, hole, j, side);
      if (sides.some((s) => crossesAny(s, outer, i, hole, j, others)) || !connectorsClear(outer, i, hole, j, sides)) continue;
      const points = join(outer, i, hole, j, sides);
      // The notch is used; the bridge's mouth and the hole's vertices are no notches.
      // `join` lays out outer[0 .. i), i′, j′, the hole's other m − 1 points, j″, i″, then outer(i .. n) from i + m + 3.
      const flags = new Uint8Array(points.length >> 1);
      flags.set(notches.subarray(0, i), 0);
      flags.set(notches.subarray(i + 1), i + m + 3);
      return { points, notches: flags, bridge: Float64Array.of(outer[2 * i], outer[2 * i + 1], hole[2 * j], hole[2 * j + 1]) };
    }
  }
  return null;
}

/**
 * The ring started at vertex j (it becomes vertex 0), without the vertices next to it, either way along the ring, that
 * lie closer to it than `BRIDGE_WIDTH`: the bridge splits vertex j into two copies half the width to either side, which
 * would land beyond such a neighbour and fold the ring (a small hole's vertices lie a pixel apart: soldier_walk1
 * turned 25° kept its contact hole, and the skeleton lost the arm and the leg round it). At least 3 vertices stay.
 */
function thinAround(ring: Float64Array, j: number): { readonly ring: Float64Array; readonly m: number } {
  const count = ring.length >> 1;
  const near = (k: number) => Math.hypot(ring[2 * k] - ring[2 * j], ring[2 * k + 1] - ring[2 * j + 1]) < BRIDGE_WIDTH;
  let after = 1;
  while (after < count - 2 && near((j + after) % count)) after++;
  let before = 1;
  while (after + before < count - 1 && near((j - before + count) % count)) before++;
  // Kept: j, then j + after … j − before (ring order).
  const m = count - (after - 1) - (before - 1);
  const out = new Float64Array(2 * m);
  out[0] = ring[2 * j];
  out[1] = ring[2 * j + 1];
  for (let c = 1; c < m; c++) {
    const k = (j + after + c - 1) % count;
    out[2 * c] = ring[2 * k];
    out[2 * c + 1] = ring[2 * k + 1];
  }
  return { ring: out, m };
}

type Segment = [number, number, number, number];

/**
 * The bridge's two sides, each from the notch to the hole: outer vertex i and hole vertex j moved half `BRIDGE_WIDTH`
 * to the `side` of the bridge (first) and to the other (second).
 */
function bridgeSides(outer: Float64Array, i: number, hole: Float64Array, j: number, side: number): [Segment, Segment] {
  const [ox, oy, hx, hy] = [outer[2 * i], outer[2 * i + 1], hole[2 * j], hole[2 * j + 1]];
  const length = Math.hypot(hx - ox, hy - oy) || 1;
  const [nx, ny] = [(-(hy - oy) / length) * (side * BRIDGE_WIDTH) / 2, ((hx - ox) / length) * (side * BRIDGE_WIDTH) / 2];
  return [[ox + nx, oy + ny, hx + nx, hy + ny], [hx - nx, hy - ny, ox - nx, oy - ny]];
}

/**
 * True when a bridge side meets an edge of a ring: the outer ring and the hole without their edges at the split
 * vertices (replaced by the joined polygon's, checked by `connectorsClear`), and the other rings whole.
 */
function crossesAny([ax, ay, bx, by]: Segment, outer: Float64Array, i: number, hole: Float64Array, j: number, others: readonly Float64Array[]): boolean {
  const rings: [Float64Array, number][] = [[outer, i], [hole, j], ...others.map((r): [Float64Array, number] => [r, -1])];
  for (const [ring, skip] of rings) {
    const count = ring.length >> 1;
    for (let e = 0; e < count; e++) {
      const f = (e + 1) % count;
      if (e === skip || f === skip) continue;
      if (segmentsIntersect(ax, ay, bx, by, ring[2 * e], ring[2 * e + 1], ring[2 * f], ring[2 * f + 1])) return true;
    }
  }
  return false;
}

/**
 * True when the four short edges that join the bridge to the rings (outer[i−1] → i′, i″ → outer[i+1], j′ → hole[j+1],
 * hole[j−1] → j″) each stay clear of the bridge's other side: false for the wrong `side`, whose copies swap places.
 */
function connectorsClear(outer: Float64Array, i: number, hole: Float64Array, j: number, [first, second]: [Segment, Segment]): boolean {
  const [n, m] = [outer.length >> 1, hole.length >> 1];
  const [a, b] = [(i + n - 1) % n, (i + 1) % n];
  const [c, d] = [(j + 1) % m, (j + m - 1) % m];
  const clear = (x0: number, y0: number, x1: number, y1: number, s: Segment) => !segmentsIntersect(x0, y0, x1, y1, ...s);
  return (
    clear(outer[2 * a], outer[2 * a + 1], first[0], first[1], second) &&
    clear(second[2], second[3], outer[2 * b], outer[2 * b + 1], first) &&
    clear(first[2], first[3], hole[2 * c], hole[2 * c + 1], second) &&
    clear(hole[2 * d], hole[2 * d + 1], second[0], second[1], first)
  );
}

/** Signed turn of the ring at vertex i (radians; positive turns left, convex for a positive ring), from the points `TURN_REACH` pixels along it each way. */
function turnAt(ring: Float64Array, i: number): number {
  const n = ring.length >> 1;
  const along = (step: number) => {
    let k = i;
    let arc = 0;
    for (let c = 1; c < n && arc < TURN_REACH; c++) {
      const next = (k + step + n) % n;
      arc += Math.hypot(ring[2 * next] - ring[2 * k], ring[2 * next + 1] - ring[2 * k + 1]);
      k = next;
    }
    return k;
  };
  const [a, b] = [along(-1), along(1)];
  const [ux, uy] = [ring[2 * i] - ring[2 * a], ring[2 * i + 1] - ring[2 * a + 1]];
  const [vx, vy] = [ring[2 * b] - ring[2 * i], ring[2 * b + 1] - ring[2 * i + 1]];
  return Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
}

/**
 * The outer ring with the hole spliced in at outer vertex i and hole vertex j: … outer[i−1], i′, j′, hole[j+1] …
 * hole[j−1], j″, i″, outer[i+1] …, where i′ j′ is the bridge's first side and j″ i″ its second.
 */
function join(outer: Float64Array, i: number, hole: Float64Array, j: number, [first, second]: [Segment, Segment]): Float64Array {
  const [n, m] = [outer.length >> 1, hole.length >> 1];
  const out = new Float64Array(2 * (n + m + 2));
  let w = 0;
  const put = (x: number, y: number) => {
    out[w++] = x;
    out[w++] = y;
  };
  for (let k = 0; k < i; k++) put(outer[2 * k], outer[2 * k + 1]);
  put(first[0], first[1]);
  put(first[2], first[3]);
  for (let c = 1; c < m; c++) put(hole[2 * ((j + c) % m)], hole[2 * ((j + c) % m) + 1]);
  put(second[0], second[1]);
  put(second[2], second[3]);
  for (let k = i + 1; k < n; k++) put(outer[2 * k], outer[2 * k + 1]);
  return out;
}
