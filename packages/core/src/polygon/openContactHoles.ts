import type { Contour } from '../types.ts';
import { signedArea } from '../math/polygonArea.ts';
import { segmentsIntersect } from '../math/segmentsIntersect.ts';
import { checkSimplePolygon } from '../check/checkSimplePolygon.ts';

/** Largest contact hole, as a fraction of the outer polygon's area: 1 % (the shared sprites' are 0.14–0.49 %). */
const MAX_HOLE_AREA = 0.01;
/** Sharpest-turn threshold of a notch of the outer outline: it turns inwards by at least 40°. */
const MIN_NOTCH_TURN = (40 * Math.PI) / 180;
/** How far along the outline each way a vertex's turn is measured, pixels (a pixel step's jag is no notch). */
const TURN_REACH = 4;
/** Longest bridge, as a multiple of the hole's distance to the outer polygon (its nearest vertex, notch or not). */
const MAX_BRIDGE = 1.5;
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
 * - its area is at most `MAX_HOLE_AREA` of the outer polygon's (a ring's hole, an arm on the hip, stay holes);
 * - a notch of the outer polygon (a vertex whose outline turns inwards by `MIN_NOTCH_TURN` or more, measured over
 *   `TURN_REACH` pixels each way) lies within `MAX_BRIDGE` times the hole's distance to the outer polygon of a hole
 *   vertex: the notch is about as near the hole as the outline is anywhere (the contact is where the parts meet; an
 *   eye's hole lies nearer the head's rim than the neck's notch); the nearest such pair is the bridge;
 * - the bridge crosses no ring, and the joined polygon is simple.
 * The bridge is `BRIDGE_WIDTH` wide: its notch vertex and hole vertex are each split in two, half the width to
 * either side of it, and the polygon runs from the notch to the hole, round the hole, and back.
 *
 * Hand-written: no library does this; it is this project's addition to the paper, which ignores holes.
 * @param polygon The simplified outer polygon (`[x0, y0, ...]`, image pixels, positive `signedArea`).
 * @param holes The simplified holes (negative `signedArea`), none sharing a point with the polygon.
 * @param obstacles Other rings no bridge may cross (the thin holes of floating cuts). Default none.
 * @returns The joined polygon, the holes kept and the bridges made.
 * @example openContactHoles(polygon, holes).holes.length // one fewer per hole between touching parts
 */
export function openContactHoles(polygon: Contour, holes: readonly Contour[], obstacles: readonly Contour[] = []): OpenedHoles {
  let outer = polygon.points;
  const kept: Contour[] = [];
  const bridges: Float64Array[] = [];
  const area = signedArea(outer);
  for (let k = 0; k < holes.length; k++) {
    const hole = holes[k].points;
    const others = [...kept, ...holes.slice(k + 1), ...obstacles].map((h) => h.points);
    const joined = Math.abs(signedArea(hole)) <= MAX_HOLE_AREA * area ? bridgeHole(outer, hole, others) : null;
    if (joined === null) {
      kept.push(holes[k]);
      continue;
    }
    outer = joined.points;
    bridges.push(joined.bridge);
  }
  return { polygon: bridges.length ? { points: outer } : polygon, holes: kept, bridges };
}

/** The outer ring joined to the hole by the shortest bridge from a notch, or null when there is none. */
function bridgeHole(outer: Float64Array, hole: Float64Array, others: readonly Float64Array[]): { points: Float64Array; bridge: Float64Array } | null {
  const n = outer.length >> 1;
  const m = hole.length >> 1;
  let nearest = Infinity;
  const pairs: [number, number, number][] = [];
  for (let i = 0; i < n; i++) {
    const notch = turnAt(outer, i) <= -MIN_NOTCH_TURN;
    for (let j = 0; j < m; j++) {
      const d = Math.hypot(outer[2 * i] - hole[2 * j], outer[2 * i + 1] - hole[2 * j + 1]);
      nearest = Math.min(nearest, d);
      if (notch) pairs.push([d, i, j]);
    }
  }
  pairs.splice(0, pairs.length, ...pairs.filter(([d]) => d <= MAX_BRIDGE * nearest));
  pairs.sort((p, q) => p[0] - q[0]);
  for (const [, i, j] of pairs) {
    if (crossesRing(outer, i, hole, j, [outer, hole, ...others])) continue;
    for (const side of [1, -1]) {
      const points = join(outer, i, hole, j, side);
      if (checkSimplePolygon(points).length === 0 && !others.some((ring) => touchesRing(points, ring))) {
        return { points, bridge: Float64Array.of(outer[2 * i], outer[2 * i + 1], hole[2 * j], hole[2 * j + 1]) };
      }
    }
  }
  return null;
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

/** True when the segment from outer vertex i to hole vertex j meets an edge of a ring other than at its own two ends. */
function crossesRing(outer: Float64Array, i: number, hole: Float64Array, j: number, rings: readonly Float64Array[]): boolean {
  const [ax, ay, bx, by] = [outer[2 * i], outer[2 * i + 1], hole[2 * j], hole[2 * j + 1]];
  for (const ring of rings) {
    const count = ring.length >> 1;
    for (let e = 0; e < count; e++) {
      const f = (e + 1) % count;
      const [cx, cy, dx, dy] = [ring[2 * e], ring[2 * e + 1], ring[2 * f], ring[2 * f + 1]];
      const sharesEnd = (cx === ax && cy === ay) || (dx === ax && dy === ay) || (cx === bx && cy === by) || (dx === bx && dy === by);
      if (!sharesEnd && segmentsIntersect(ax, ay, bx, by, cx, cy, dx, dy)) return true;
    }
  }
  return false;
}

/** True when an edge of ring a meets an edge of ring b. */
function touchesRing(a: Float64Array, b: Float64Array): boolean {
  const [n, m] = [a.length >> 1, b.length >> 1];
  for (let e = 0; e < n; e++) {
    const f = (e + 1) % n;
    for (let g = 0; g < m; g++) {
      const h = (g + 1) % m;
      if (segmentsIntersect(a[2 * e], a[2 * e + 1], a[2 * f], a[2 * f + 1], b[2 * g], b[2 * g + 1], b[2 * h], b[2 * h + 1])) return true;
    }
  }
  return false;
}

/**
 * The outer ring with the hole spliced in at outer vertex i and hole vertex j: … outer[i−1], i′, j′, hole[j+1] … hole[j−1],
 * j″, i″, outer[i+1] …, where ′ and ″ lie half `BRIDGE_WIDTH` to either side of the bridge (`side` picks which is which).
 */
function join(outer: Float64Array, i: number, hole: Float64Array, j: number, side: number): Float64Array {
  const [n, m] = [outer.length >> 1, hole.length >> 1];
  const [ox, oy, hx, hy] = [outer[2 * i], outer[2 * i + 1], hole[2 * j], hole[2 * j + 1]];
  const length = Math.hypot(hx - ox, hy - oy) || 1;
  const [nx, ny] = [(-(hy - oy) / length) * (side * BRIDGE_WIDTH) / 2, ((hx - ox) / length) * (side * BRIDGE_WIDTH) / 2];
  const out = new Float64Array(2 * (n + m + 3));
  let w = 0;
  const put = (x: number, y: number) => {
    out[w++] = x;
    out[w++] = y;
  };
  for (let k = 0; k < i; k++) put(outer[2 * k], outer[2 * k + 1]);
  put(ox + nx, oy + ny);
  put(hx + nx, hy + ny);
  for (let c = 1; c < m; c++) put(hole[2 * ((j + c) % m)], hole[2 * ((j + c) % m) + 1]);
  put(hx - nx, hy - ny);
  put(ox - nx, oy - ny);
  for (let k = i + 1; k < n; k++) put(outer[2 * k], outer[2 * k + 1]);
  return out.slice(0, w);
}
