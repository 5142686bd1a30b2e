import type { TriMesh } from '../types.ts';
import { segmentDistance } from '../cuts/segmentDistance.ts';
import { triangleContains } from '../pick/triangleContains.ts';

/**
 * The softness of the weights, as a fraction of the winner's clearance r: weights fall by e per `softness`·r of
 * score. Small enough that a round cap's centre keeps its place (the weighted mean leans towards the tip by about
 * 1.6 × `softness`·r, the score falling slower forwards than backwards: 1.2 px on a stick figure's head of radius
 * 28), large enough to blend two maxima a pixel's worth of score apart (a dome's back, a flat sole).
 */
const softness = 0.03;
/** How far from the winner the grid reaches, in its clearances r: past r the weights are negligible on a round cap. */
const reach = 1;
/** Grid spacing, in the winner's clearances r. */
const spacing = 0.1;
/** Scores this many `softness`·r below the winner's weigh under e^−30 ≈ 1e−13 of it: their exact clearance is not needed. */
const NEGLIGIBLE = 30;

/** What `smoothCapCentre` needs of `placeEndJoint`'s search: the score and where it may look. */
export interface CapSearch {
  /** The limb's unit direction at its end (image pixels). */
  readonly dx: number;
  readonly dy: number;
  /** The weight of a disc's size in the score c·d + `sizeWeight`·r(c). */
  readonly sizeWeight: number;
  /** Triangles of the limb's end (the first `count` entries of `region`): the points may lie only there. */
  readonly region: Int32Array;
  readonly count: number;
  /** Whether a point may hold the joint (its depth from the branch point, `placeEndJoint`). */
  readonly allowed: (x: number, y: number) => boolean;
}

/**
 * The score-weighted mean of the points near a cap score's winner: the end joint made continuous in the outline.
 *
 * Why: the cap score's maximum is sought among a few candidates that depend on where the outline's samples fall
 * (`placeEndJoint`), and the distance r(c) it uses is to the nearest outline vertex, which overestimates it between
 * samples. On a round cap that leaves the winner a pixel or two off the centre, on a dome or a flat sole (a ridge of
 * near-equal scores) it jumps along the ridge as the sampling changes (a rescale of the picture moved a ladybird's
 * back joint 6.8 px). Here the score c·d + w·r(c) is evaluated on a grid (spacing 0.1 r, within r of the winner,
 * aligned with d so that turning the picture turns the grid, inside the limb's end and where `allowed`), with r the
 * exact distance to the outline's edges, and the points are averaged with weights exp((score − best) / (0.03 r)). A
 * sharp maximum keeps its place, a ridge gives its middle, and the answer moves little when the samples move. Written
 * by hand: no library computes this.
 *
 * @param mesh The contour CDT (`vertices` `[x0, y0, ...]`, image pixels).
 * @param segments The mesh's outline, `[x0, y0, x1, y1, ...]` per edge (`outlineSegments`), image pixels.
 * @param x The winner's position (image pixels), inside the region.
 * @param y The winner's position.
 * @param search The score and the region.
 * @returns The weighted mean and a region triangle holding it, or null when no grid point qualifies or the mean
 *   falls outside the region (a bent end): then the winner stands.
 * @example smoothCapCentre(mesh, outlineSegments(mesh), 44, 36, search) // { x: 44.3, y: 35.8, triangle: 17 }
 */
export function smoothCapCentre(mesh: TriMesh, segments: Float64Array, x: number, y: number, search: CapSearch): { x: number; y: number; triangle: number } | null {
  const { dx, dy, sizeWeight, region, count, allowed } = search;
  const near = segmentsNear(segments, x, y);
  const r = near.distances.length > 0 ? near.distances[0] : Infinity;
  if (!(r > 0 && r < Infinity)) return null;
  const tau = softness * r;
  const step = spacing * r;
  const half = Math.floor(reach / spacing);
  const side = 2 * half + 1;
  const seen = new Uint8Array(side * side);
  const best = x * dx + y * dy + sizeWeight * r;
  let weights = 0;
  let sumX = 0;
  let sumY = 0;
  // Per region triangle, the grid points in its bounding box (grid coordinates along d and across it).
  const { vertices, triangles } = mesh;
  for (let k = 0; k < count; k++) {
    const t = region[k];
    let loU = Infinity;
    let hiU = -Infinity;
    let loV = Infinity;
    let hiV = -Infinity;
    for (let c = 0; c < 3; c++) {
      const px = vertices[2 * triangles[3 * t + c]] - x;
      const py = vertices[2 * triangles[3 * t + c] + 1] - y;
      const u = (px * dx + py * dy) / step;
      const v = (py * dx - px * dy) / step;
      loU = Math.min(loU, u);
      hiU = Math.max(hiU, u);
      loV = Math.min(loV, v);
      hiV = Math.max(hiV, v);
    }
    for (let i = Math.max(-half, Math.ceil(loU)); i <= Math.min(half, Math.floor(hiU)); i++) {
      for (let j = Math.max(-half, Math.ceil(loV)); j <= Math.min(half, Math.floor(hiV)); j++) {
        const cell = (i + half) * side + j + half;
        if (seen[cell] || i * i + j * j > half * half) continue;
        const gx = x + step * (i * dx - j * dy);
        const gy = y + step * (i * dy + j * dx);
        if (!triangleContains(vertices, triangles, t, gx, gy)) continue;
        seen[cell] = 1;
        if (!allowed(gx, gy)) continue;
        const along = gx * dx + gy * dy;
        // Below this clearance the point's weight is under e^−30 of the winner's: its scan may stop there.
        const floor = (best - NEGLIGIBLE * tau - along) / sizeWeight;
        const score = along + sizeWeight * clearance(near, gx, gy, step * Math.sqrt(i * i + j * j), floor);
        const weight = Math.exp((score - best) / tau);
        weights += weight;
        sumX += weight * gx;
        sumY += weight * gy;
      }
    }
  }
  if (!(weights > 0)) return null;
  const meanX = sumX / weights;
  const meanY = sumY / weights;
  for (let k = 0; k < count; k++) if (triangleContains(vertices, triangles, region[k], meanX, meanY)) return { x: meanX, y: meanY, triangle: region[k] };
  return null;
}

/**
 * The outline segments that can be nearest to a grid point, nearest to (x, y) first, with their distances from it:
 * those within (1 + 2 `reach`) r of (x, y), r its distance to the outline (a grid point lies within `reach` r of it,
 * so its own distance is at most (1 + `reach`) r).
 */
function segmentsNear(segments: Float64Array, x: number, y: number): { segments: Float64Array; distances: Float64Array } {
  const distances = new Float64Array(segments.length / 4);
  let nearest = Infinity;
  for (let i = 0; i < distances.length; i++) {
    distances[i] = segmentDistance(x, y, segments[4 * i], segments[4 * i + 1], segments[4 * i + 2], segments[4 * i + 3]);
    nearest = Math.min(nearest, distances[i]);
  }
  const limit = (1 + 2 * reach) * nearest;
  const kept = Array.from(distances.keys()).filter((i) => distances[i] <= limit).sort((i, j) => distances[i] - distances[j]);
  const out = new Float64Array(4 * kept.length);
  kept.forEach((i, n) => out.set(segments.subarray(4 * i, 4 * i + 4), 4 * n));
  return { segments: out, distances: Float64Array.from(kept, (i) => distances[i]) };
}

/**
 * Distance from (x, y) to the nearest of the sorted segments, pixels (Infinity for none), `offset` being the
 * distance from (x, y) to the point they are sorted from: a segment d from there is at least d − offset from
 * (x, y), so the scan stops once that reaches the nearest found, or once the nearest found is under `floor`
 * (the caller has no use for the exact value then).
 */
function clearance(near: { segments: Float64Array; distances: Float64Array }, x: number, y: number, offset: number, floor: number): number {
  const { segments: s, distances } = near;
  let nearest = Infinity;
  let nearest2 = Infinity;
  for (let i = 0; i < distances.length && distances[i] - offset < nearest; i++) {
    // segmentDistance, inlined: this is the inner loop of the grid.
    const ax = s[4 * i];
    const ay = s[4 * i + 1];
    const ex = s[4 * i + 2] - ax;
    const ey = s[4 * i + 3] - ay;
    const length2 = ex * ex + ey * ey;
    const u = length2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / length2)) : 0;
    const qx = ax + u * ex - x;
    const qy = ay + u * ey - y;
    const d2 = qx * qx + qy * qy;
    if (d2 < nearest2) {
      nearest2 = d2;
      nearest = Math.sqrt(d2);
      if (nearest < floor) break;
    }
  }
  return nearest;
}
