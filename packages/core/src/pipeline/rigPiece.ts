import type { Contour, ContourSet } from '../types.ts';
import type { RigOptions, RigPiece, RigTimings } from './buildRig.ts';
import { simplifyContour } from '../polygon/simplifyContour.ts';
import { triangulatePolygon } from '../triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../triangulate/classifyTriangles.ts';
import { extractChordalAxis } from '../axis/extractChordalAxis.ts';
import { buildSkeleton } from '../skeleton/buildSkeleton.ts';
import { findLoopCuts } from '../pick/findLoopCuts.ts';
import { signedArea } from '../math/polygonArea.ts';
import { isHoneError } from '../errors.ts';
import { placeCuts } from '../cuts/placeCuts.ts';
import { openContactHoles } from '../polygon/openContactHoles.ts';
import { lapTime, now } from './lapTime.ts';

/** Default smallest hole honoured, in square pixels: a one-pixel hole (area 2 on pixel centres) is noise. */
export const defaultMinHoleArea = 3;

/**
 * Runs the per-piece part of the pipeline on one piece's traced contours: polygon → CDT (honouring holes)
 * → chordal axis → skeleton, plus the loop cuts of its holes.
 *
 * Holes (unless `options.holes` is false) are simplified like the outer contour; a small one where two parts touch
 * is opened into the outer polygon by a thin bridge (`openContactHoles`; not with `options.openContacts` false), so
 * the polygon used then runs round it; a hole is left out (its
 * area triangulated as if filled) when its polygon has under 3 points or less than `minHoleArea` square
 * pixels, when it shares a point with the outer polygon or a hole already taken (a one-pixel wall), or when
 * the CDT cannot honour it (its simplified outline crosses another ring): then holes are added one at a time
 * and each one that makes the CDT fail is dropped. `holes` of the result lists exactly the holes used.
 * `loopCuts` holds the cuts the user asked for (`options.loopCuts` points inside this piece, see `findLoopCuts`),
 * else nothing: picking then cuts each loop itself (`partRegion`).
 * Cuts (`options.cuts`) are placed on the simplified polygon by `placeCuts`: a cut joined to the outline is a thin
 * notch of the outer polygon (the mesh stays one ring, a tree), a floating one a thin hole honoured like the
 * others (whatever `options.holes` says); `cuts` of the result lists the centre lines used.
 * @param contours The piece's traced outer contour and holes (image pixels).
 * @param options The pipeline options (`detail`, `holes`, `minHoleArea`, `loopCuts`, `skeleton`).
 * @param timings Filled with the stage times in milliseconds when given.
 * @param t The start time of the contour stage (`performance.now()`).
 * @throws HoneError `TRIANGULATION_FAILED` when the outer polygon itself cannot be triangulated; `NO_SKELETON`.
 * @example const piece = rigPiece(traceContours(mask), {}); piece.skeleton.bones
 */
export function rigPiece(contours: ContourSet, options: RigOptions, timings?: RigTimings, t = now()): RigPiece {
  const detail = options.detail ?? 0.5;
  // Cuts (RigOptions.cuts, inner lines) become thin notches of the polygon or thin holes (`placeCuts`); none: as before.
  const placed = placeCuts(simplifyContour(contours.outer, { detail }), options.cuts ?? [], options.cutSnap === undefined ? {} : { snap: options.cutSnap });
  const traced = options.holes === false ? [] : candidateHoles(placed.polygon, contours.holes, detail, options.minHoleArea ?? defaultMinHoleArea);
  // Small holes where two parts touch are opened into the outline, so each part keeps its own limb (`openContactHoles`).
  let opened = options.openContacts === false || traced.length === 0 ? null : openContactHoles(placed.polygon, traced, placed.holes);
  if (opened && opened.bridges.length === 0) opened = null;
  t = lapTime(timings, 'contour', t);
  let polygon = opened ? opened.polygon : placed.polygon;
  let triangulation: ReturnType<typeof triangulateHoles>;
  try {
    const kept = opened ? opened.holes : traced;
    triangulation = triangulateHoles(polygon, placed.holes.length ? [...kept, ...placed.holes] : kept);
  } catch (error) {
    // Safety net: a joined polygon the CDT cannot take is dropped, and the holes are kept as they were.
    if (!opened || !isHoneError(error) || error.code !== 'TRIANGULATION_FAILED') throw error;
    polygon = placed.polygon;
    triangulation = triangulateHoles(polygon, placed.holes.length ? [...traced, ...placed.holes] : traced);
  }
  const { holes, triangulated } = triangulation;
  const mesh = classifyTriangles(triangulated);
  t = lapTime(timings, 'triangulate', t);
  const axis = extractChordalAxis(mesh);
  t = lapTime(timings, 'axis', t);
  const skeleton = buildSkeleton(axis, mesh, options.skeleton);
  const near = holes.length > 0 && options.loopCuts ? pointsInside(options.loopCuts, polygon.points) : null;
  const loopCuts = near && near.length > 0 ? findLoopCuts(mesh, near) : new Uint32Array(0);
  lapTime(timings, 'skeleton', t);
  // The cuts used: every notch, and the floating slits whose thin hole the CDT honoured.
  const cuts = placed.cuts.filter((cut) => !placed.holeCuts.includes(cut) || holes.includes(placed.holes[placed.holeCuts.indexOf(cut)]));
  const contacts = opened && polygon === opened.polygon ? { contacts: opened.bridges } : {};
  return { contours, polygon, holes, mesh, axis, skeleton, loopCuts, cuts, ...contacts, area: ringArea(polygon) - holes.reduce((sum, h) => sum + ringArea(h), 0) };
}

/** The simplified holes big enough to honour that share no point with the outer polygon or each other. */
function candidateHoles(polygon: Contour, traced: readonly Contour[], detail: number, minArea: number): Contour[] {
  if (traced.length === 0) return [];
  const taken = new Set<string>();
  const key = (p: Float64Array, i: number) => `${p[i]},${p[i + 1]}`;
  for (let i = 0; i < polygon.points.length; i += 2) taken.add(key(polygon.points, i));
  const holes: Contour[] = [];
  for (const hole of traced) {
    const simplified = simplifyContour(hole, { detail });
    const p = simplified.points;
    if (p.length < 6 || ringArea(simplified) < minArea) continue;
    let shared = false;
    for (let i = 0; i < p.length && !shared; i += 2) shared = taken.has(key(p, i));
    if (shared) continue;
    for (let i = 0; i < p.length; i += 2) taken.add(key(p, i));
    holes.push(simplified);
  }
  return holes;
}

/** Triangulates with all holes, or, when that fails, with each hole that the CDT can honour along with the earlier ones. */
function triangulateHoles(polygon: Contour, candidates: Contour[]) {
  if (candidates.length === 0) return { holes: candidates, triangulated: triangulatePolygon(polygon) };
  try {
    return { holes: candidates, triangulated: triangulatePolygon(polygon, candidates) };
  } catch (error) {
    if (!isHoneError(error) || error.code !== 'TRIANGULATION_FAILED') throw error;
  }
  const holes: Contour[] = [];
  let triangulated = triangulatePolygon(polygon);
  for (const hole of candidates) {
    try {
      triangulated = triangulatePolygon(polygon, [...holes, hole]);
      holes.push(hole);
    } catch (error) {
      if (!isHoneError(error) || error.code !== 'TRIANGULATION_FAILED') throw error;
    }
  }
  return { holes, triangulated };
}

/** The points `[x0, y0, ...]` that lie inside the polygon (even–odd rule): the loop-cut points meant for this piece. */
function pointsInside(points: Float64Array, polygon: Float64Array): Float64Array {
  const out: number[] = [];
  const n = polygon.length >> 1;
  for (let q = 0; q + 1 < points.length; q += 2) {
    const x = points[q];
    const y = points[q + 1];
    let inside = false;
    for (let i = 0, j = n - 1; i < n; j = i++) {
      const yi = polygon[2 * i + 1];
      const yj = polygon[2 * j + 1];
      if (yi > y !== yj > y && x < ((polygon[2 * j] - polygon[2 * i]) * (y - yi)) / (yj - yi) + polygon[2 * i]) inside = !inside;
    }
    if (inside) out.push(x, y);
  }
  return Float64Array.from(out);
}

function ringArea(contour: Contour): number {
  return Math.abs(signedArea(contour.points));
}
