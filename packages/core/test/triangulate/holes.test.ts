// The CDT with holes: hole edges constrained, nothing inside a hole, the dual graph with one cycle per hole.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { extractChordalAxis } from '../../src/axis/extractChordalAxis.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { checkAxis } from '../../src/check/checkAxis.ts';
import { TriangleClass, type Contour, type TriMesh } from '../../src/types.ts';
import { isHoneError } from '../../src/errors.ts';
import { insidePolygon } from '../helpers/insidePolygon.ts';

/** A regular n-gon of radius r about (cx, cy), turned by `phase` radians, walked clockwise or not on screen. */
function circle(n: number, r: number, cx = 200, cy = 200, phase = 0.1, reverse = false): Contour {
  const p: number[] = [];
  for (let i = 0; i < n; i++) {
    const a = phase + ((reverse ? -1 : 1) * 2 * Math.PI * i) / n;
    p.push(cx + r * Math.cos(a), cy + r * Math.sin(a));
  }
  return { points: Float64Array.from(p) };
}

/** Ids of the triangles whose centroid lies inside `hole`. */
function trianglesInside(mesh: TriMesh, hole: Contour): number[] {
  const out: number[] = [];
  const { vertices: v, triangles: t } = mesh;
  for (let k = 0; k < t.length / 3; k++) {
    const x = (v[2 * t[3 * k]] + v[2 * t[3 * k + 1]] + v[2 * t[3 * k + 2]]) / 3;
    const y = (v[2 * t[3 * k] + 1] + v[2 * t[3 * k + 1] + 1] + v[2 * t[3 * k + 2] + 1]) / 3;
    if (insidePolygon(hole.points, x, y)) out.push(k);
  }
  return out;
}

describe('triangulatePolygon with holes', () => {
  for (const reverse of [false, true]) {
    it(`a ring (hole walked ${reverse ? 'the other way' : 'the same way'}): tiles outer − hole, n − 2 + 2 triangles, all sleeves, none inside the hole`, () => {
      const outer = circle(40, 80);
      const hole = circle(24, 50, 200, 200, 0.3, reverse);
      const mesh = triangulatePolygon(outer, [hole]);
      expect(checkTriMesh(mesh, outer, [hole])).toEqual([]);
      expect(mesh.triangles.length / 3).toBe(40 + 24 - 2 + 2);
      expect(trianglesInside(mesh, hole)).toEqual([]);
      const classes = classifyTriangles(mesh).classes;
      expect(classes.every((c) => c === TriangleClass.sleeve)).toBe(true);
      // The vertices are the outer points, then the hole's, in order.
      expect(Array.from(mesh.vertices.subarray(0, 80))).toEqual(Array.from(outer.points));
      expect(Array.from(mesh.vertices.subarray(80))).toEqual(Array.from(hole.points));
    });
  }

  it('the ring axis is one closed cycle of chord midpoints (no end to prune from)', () => {
    const mesh = classifyTriangles(triangulatePolygon(circle(40, 80), [circle(24, 50)]));
    const axis = extractChordalAxis(mesh);
    expect(checkAxis(axis, mesh, 1)).toEqual([]);
    expect(axis.edges.length / 2).toBe(axis.vertices.length / 2);
    expect(checkAxis(axis, mesh).join()).toMatch(/not a tree/);
  });

  it('two holes in a slab: 2 cycles, nothing inside either hole, holes listed after the outer points', () => {
    const outer: Contour = { points: Float64Array.from([0, 0, 300, 0, 300, 100, 0, 100]) };
    const a = circle(12, 25, 75, 50);
    const b = circle(9, 20, 220, 50, 0.2, true);
    const mesh = triangulatePolygon(outer, [a, b]);
    expect(checkTriMesh(mesh, outer, [a, b])).toEqual([]);
    expect(mesh.triangles.length / 3).toBe(4 + 12 + 9 - 2 + 4);
    expect(trianglesInside(mesh, a)).toEqual([]);
    expect(trianglesInside(mesh, b)).toEqual([]);
    const axis = extractChordalAxis(classifyTriangles(mesh));
    expect(checkAxis(axis, mesh, 2)).toEqual([]);
  });

  it('property: random star polygons with a random polygon hole near the centre tile exactly', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 60, max: 100, noNaN: true }), { minLength: 8, maxLength: 30 }),
        fc.array(fc.double({ min: 10, max: 30, noNaN: true }), { minLength: 3, maxLength: 16 }),
        fc.double({ min: 0, max: 6.28, noNaN: true }),
        (outerRadii, holeRadii, phase) => {
          const ring = (radii: number[], turn: number): Contour => ({
            points: Float64Array.from(radii.flatMap((r, i) => [200 + r * Math.cos(turn + (2 * Math.PI * i) / radii.length), 200 + r * Math.sin(turn + (2 * Math.PI * i) / radii.length)])),
          });
          const outer = ring(outerRadii, 0);
          const hole = ring(holeRadii, phase);
          const mesh = triangulatePolygon(outer, [hole]);
          expect(checkTriMesh(mesh, outer, [hole])).toEqual([]);
          expect(trianglesInside(mesh, hole)).toEqual([]);
          const classified = classifyTriangles(mesh);
          expect(checkAxis(extractChordalAxis(classified), classified, 1)).toEqual([]);
        },
      ),
      { numRuns: 150 },
    );
  });

  it('checkTriMesh with holes sees a mesh that fills the hole, and a mesh missing a hole edge', () => {
    const outer = circle(40, 80);
    const hole = circle(24, 50);
    const filled = triangulatePolygon(outer);
    // Pretend the filled mesh's vertices include the hole: compare against the holed layout.
    const holed = triangulatePolygon(outer, [hole]);
    expect(checkTriMesh(filled, outer, [hole]).join()).toMatch(/vertices/);
    const broken = { ...holed, neighbors: holed.neighbors.map((n, h) => (h === holed.neighbors.findIndex((x) => x < 0) ? 0 : n)) };
    expect(checkTriMesh(broken, outer, [hole]).length).toBeGreaterThan(0);
  });

  it('refuses a hole outside the polygon, and a hole crossing it, with TRIANGULATION_FAILED', () => {
    const outer = circle(20, 50);
    for (const hole of [circle(8, 10, 400, 400), circle(8, 20, 240, 200)]) {
      let code = '';
      try {
        triangulatePolygon(outer, [hole]);
      } catch (error) {
        if (isHoneError(error)) code = error.code;
      }
      expect(code).toBe('TRIANGULATION_FAILED');
    }
  });

  it('without holes the result is what it always was (same triangles as the hole-free call)', () => {
    const outer = circle(30, 80);
    expect(Array.from(triangulatePolygon(outer, []).triangles)).toEqual(Array.from(triangulatePolygon(outer).triangles));
  });
});
