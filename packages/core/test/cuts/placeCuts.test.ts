// placeCuts: cut strokes become thin notches of the outer polygon (joined to the outline) or thin holes (floating).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { placeCuts } from '../../src/cuts/placeCuts.ts';
import { clipCut } from '../../src/cuts/clipCut.ts';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { checkSimplePolygon } from '../../src/check/checkSimplePolygon.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { distanceToRing } from '../../src/cuts/distanceToRing.ts';
import { signedArea } from '../../src/math/polygonArea.ts';
import { isHoneError } from '../../src/errors.ts';

/** A 100 × 60 rectangle with points every 5 px (positive signed area, as traced outlines). */
function rectangle(): Float64Array {
  const out: number[] = [];
  for (let x = 0; x < 100; x += 5) out.push(x, 0);
  for (let y = 0; y < 60; y += 5) out.push(100, y);
  for (let x = 100; x > 0; x -= 5) out.push(x, 60);
  for (let y = 60; y > 0; y -= 5) out.push(0, y);
  const points = Float64Array.from(out);
  return signedArea(points) > 0 ? points : reverse(points);
}

function reverse(points: Float64Array): Float64Array {
  const out = new Float64Array(points.length);
  for (let i = 0; i < points.length; i += 2) out.set([points[i], points[i + 1]], points.length - 2 - i);
  return out;
}

/** Number of dual-graph cycles of a triangulation: interior edges − (triangles − 1). */
function cycles(mesh: { neighbors: Int32Array }): number {
  let interior = 0;
  for (const t of mesh.neighbors) if (t >= 0) interior++;
  return interior / 2 - (mesh.neighbors.length / 3 - 1);
}

describe('placeCuts', () => {
  const polygon = { points: rectangle() };

  it('without cuts returns the polygon itself: the paper pipeline is untouched', () => {
    const placed = placeCuts(polygon, []);
    expect(placed.polygon).toBe(polygon);
    expect(placed.holes).toEqual([]);
    expect(placed.cuts).toEqual([]);
  });

  it('a cut entering from the outline is a notch: still one ring, a tree, and the slit edges are contour edges', () => {
    const placed = placeCuts(polygon, [Float64Array.of(-10, 30, 70, 30)]);
    expect(placed.holes).toEqual([]);
    expect(placed.cuts).toHaveLength(1);
    expect(checkSimplePolygon(placed.polygon.points, 1e-3)).toEqual([]);
    // The notch is 1 px wide and about 70 px long: it takes about 70 px² from the rectangle.
    const area = Math.abs(signedArea(placed.polygon.points));
    expect(area).toBeLessThan(6000);
    expect(area).toBeGreaterThan(6000 - 71);
    const mesh = classifyTriangles(triangulatePolygon(placed.polygon));
    expect(checkTriMesh(mesh, placed.polygon)).toEqual([]);
    expect(cycles(mesh)).toBe(0);
    // The mouth is on the left side (x = 0; kept 1.5 px off the outline's vertex at y = 30), the tip at the cut's end.
    const line = placed.cuts[0];
    expect(line[0]).toBeCloseTo(0, 6);
    expect(Math.abs(line[1] - 30)).toBeLessThanOrEqual(1.5 + 1e-9);
    expect(line[line.length - 2]).toBeCloseTo(70, 6);
  });

  it('a floating cut is a thin hole: the CDT honours it and gains one cycle', () => {
    const placed = placeCuts(polygon, [Float64Array.of(30, 30, 70, 30)]);
    expect(placed.holes).toHaveLength(1);
    expect(placed.polygon).toBe(polygon);
    expect(checkSimplePolygon(placed.holes[0].points, 1e-3)).toEqual([]);
    const mesh = triangulatePolygon(placed.polygon, placed.holes);
    expect(cycles(mesh)).toBe(1);
  });

  it('a cut wholly outside, or too short inside, is ignored', () => {
    expect(placeCuts(polygon, [Float64Array.of(-50, -50, -10, -10)]).cuts).toEqual([]);
    expect(placeCuts(polygon, [Float64Array.of(50, 30, 51, 30)]).cuts).toEqual([]);
  });

  it('a cut across the whole shape never cuts it in two: one end joined, the other left clear of the outline', () => {
    const placed = placeCuts(polygon, [Float64Array.of(-10, 30, 110, 30)]);
    expect(placed.cuts).toHaveLength(1);
    const line = placed.cuts[0];
    expect(distanceToRing(polygon.points, line[line.length - 2], line[line.length - 1])).toBeGreaterThanOrEqual(2 - 1e-9);
    const mesh = triangulatePolygon(placed.polygon);
    expect(cycles(mesh)).toBe(0);
  });

  it('throws BAD_COORDINATES for a cut with NaN', () => {
    try {
      placeCuts(polygon, [Float64Array.of(0, 0, Number.NaN, 3)]);
      expect.unreachable();
    } catch (error) {
      expect(isHoneError(error) && error.code).toBe('BAD_COORDINATES');
    }
  });

  it('property: for random polylines the notched polygon is simple and triangulates to a tree, holes to one cycle each', () => {
    const point = fc.tuple(fc.double({ min: -20, max: 120, noNaN: true }), fc.double({ min: -20, max: 80, noNaN: true }));
    fc.assert(
      fc.property(fc.array(point, { minLength: 2, maxLength: 5 }), (pts) => {
        const cut = Float64Array.from(pts.flat());
        const placed = placeCuts(polygon, [cut]);
        expect(checkSimplePolygon(placed.polygon.points, 1e-3)).toEqual([]);
        let mesh;
        try {
          mesh = triangulatePolygon(placed.polygon, placed.holes);
        } catch {
          // A hole the CDT cannot honour is dropped by rigPiece; the notched polygon alone must always work.
          mesh = triangulatePolygon(placed.polygon);
          expect(cycles(mesh)).toBe(0);
          return;
        }
        expect(cycles(mesh)).toBe(placed.holes.length);
        // Every slit point stays inside the shape.
        for (const line of placed.cuts) {
          for (let i = 2; i < line.length; i += 2) expect(distanceToRing(polygon.points, line[i], line[i + 1])).toBeGreaterThan(1);
        }
      }),
      { numRuns: 60, seed: 7 },
    );
  });
});

describe('clipCut', () => {
  it('keeps the inside stretch at the clearance, evenly resampled', () => {
    const stretches = clipCut(Float64Array.of(-10, 30, 50, 30), rectangle(), 2, 4, 8);
    expect(stretches).toHaveLength(1);
    const s = stretches[0];
    expect(s[0]).toBeCloseTo(2, 6);
    expect(s[s.length - 2]).toBeCloseTo(50, 6);
    for (let i = 2; i < s.length; i += 2) expect(Math.hypot(s[i] - s[i - 2], s[i + 1] - s[i - 1])).toBeCloseTo(4, 0);
  });

  it('a stroke that leaves and re-enters gives two stretches', () => {
    const concave = { points: Float64Array.of(0, 0, 100, 0, 100, 60, 60, 60, 60, 20, 40, 20, 40, 60, 0, 60) };
    expect(clipCut(Float64Array.of(5, 40, 95, 40), concave.points, 2, 4, 8)).toHaveLength(2);
  });
});
