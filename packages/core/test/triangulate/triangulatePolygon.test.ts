import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { orient } from '../../src/math/orient.ts';
import { TriangleClass, type Contour, type TriMesh } from '../../src/types.ts';
import { HoneError } from '../../src/errors.ts';
import * as S from './shapes.ts';
import { arbitraryBlob, arbitraryStar } from './arbitraryPolygons.ts';
import { nonDelaunayEdges } from './meshChecks.ts';

const named: Record<string, Contour> = {
  square: S.polygonOf([[0, 0], [4, 0], [4, 4], [0, 4]]),
  triangle: S.polygonOf([[0, 0], [4, 0], [0, 4]]),
  'regular 64-gon (cocircular)': S.regularPolygon(64),
  'star 5': S.starPolygon(5),
  capsule: S.capsulePolygon(),
  cross: S.crossPolygon(),
  'comb 4': S.combPolygon(4),
  L: S.lPolygon(),
  'L, corners only': S.lPolygon(0),
  'stick figure': S.stickFigurePolygon(),
};

function contourEdgeCounts(mesh: TriMesh): number[] {
  const out: number[] = [];
  for (let t = 0; t < mesh.neighbors.length / 3; t++) out.push([0, 1, 2].filter((k) => mesh.neighbors[3 * t + k] < 0).length);
  return out;
}

describe('triangulatePolygon', () => {
  for (const [name, polygon] of Object.entries(named)) {
    test(`${name}: tiles the polygon, is constrained Delaunay (up to rounding), in both orientations`, () => {
      for (const p of [polygon, S.reversed(polygon)]) {
        const mesh = triangulatePolygon(p);
        expect(checkTriMesh(mesh, p)).toEqual([]);
        expect(mesh.triangles.length / 3).toBe(p.points.length / 2 - 2);
        expect(nonDelaunayEdges(mesh)).toBe(0);
        expect(Array.from(mesh.vertices)).toEqual(Array.from(p.points));
      }
    });
  }

  test('square: two triangles, counter-clockwise on screen (orient > 0), each with 2 contour edges', () => {
    const mesh = triangulatePolygon(named.square);
    expect(mesh.triangles.length).toBe(6);
    for (let t = 0; t < 2; t++) expect(orient(mesh.vertices, mesh.triangles[3 * t], mesh.triangles[3 * t + 1], mesh.triangles[3 * t + 2])).toBeGreaterThan(0);
    expect(contourEdgeCounts(mesh)).toEqual([2, 2]);
  });

  test('an L with corners only: a reflex corner is kept outside (no triangle over the notch)', () => {
    const p = S.polygonOf([[0, 0], [10, 0], [10, 4], [4, 4], [4, 10], [0, 10]]);
    const mesh = triangulatePolygon(p);
    expect(checkTriMesh(mesh, p)).toEqual([]);
    expect(mesh.triangles.length / 3).toBe(4);
  });

  const failures: [string, Contour, string, RegExp][] = [
    ['collinear points', S.polygonOf([[0, 0], [1, 1], [2, 2], [3, 3]]), 'TRIANGULATION_FAILED', /collinear/],
    ['a bow-tie (self-crossing)', S.polygonOf([[0, 0], [10, 10], [10, 0], [0, 10]]), 'TRIANGULATION_FAILED', /crosses itself|not simple/],
    ['a duplicate point', S.polygonOf([[0, 0], [10, 0], [10, 10], [10, 0], [0, 10]]), 'TRIANGULATION_FAILED', /duplicate point/],
    ['a point on another edge', S.polygonOf([[0, 0], [10, 0], [10, 10], [5, 0], [0, 10]]), 'TRIANGULATION_FAILED', /lies on|not simple|crosses/],
    ['two points', S.polygonOf([[0, 0], [1, 1]]), 'TOO_FEW_POINTS', /at least 3 points/],
    ['a NaN coordinate', S.polygonOf([[0, 0], [1, NaN], [0, 1]]), 'BAD_COORDINATES', /point 1/],
  ];
  for (const [what, polygon, code, message] of failures) {
    test(`${what} → HoneError ${code}`, () => {
      let error: unknown;
      try {
        triangulatePolygon(polygon);
      } catch (e) {
        error = e;
      }
      expect(error).toBeInstanceOf(HoneError);
      expect((error as HoneError).code).toBe(code);
      expect((error as HoneError).message).toMatch(message);
    });
  }

  test('property: random star-shaped polygons tile exactly, same triangles in both orientations', () => {
    fc.assert(
      fc.property(arbitraryStar(), (polygon) => {
        const mesh = triangulatePolygon(polygon);
        expect(checkTriMesh(mesh, polygon)).toEqual([]);
        expect(nonDelaunayEdges(mesh)).toBe(0);
        // Only a CDT without cocircular quadruples is unique; shrinking finds the degenerate ones.
        if (nonDelaunayEdges(mesh, true) > 0) return;
        const n = polygon.points.length / 2;
        const back = triangulatePolygon(S.reversed(polygon));
        expect(triangleSet(back, (i) => n - 1 - i)).toEqual(triangleSet(mesh, (i) => i));
      }),
      { numRuns: 200, seed: 42 },
    );
  });

  test('property: random orthogonal blobs (many cocircular points) tile exactly', () => {
    fc.assert(
      fc.property(arbitraryBlob(), (polygon) => {
        const mesh = triangulatePolygon(polygon);
        expect(checkTriMesh(mesh, polygon)).toEqual([]);
        expect(checkTriMesh(triangulatePolygon(S.reversed(polygon)), S.reversed(polygon))).toEqual([]);
      }),
      { numRuns: 150, seed: 7 },
    );
  });
});

function triangleSet(mesh: TriMesh, id: (i: number) => number): string[] {
  const out: string[] = [];
  for (let t = 0; t < mesh.triangles.length; t += 3) out.push([mesh.triangles[t], mesh.triangles[t + 1], mesh.triangles[t + 2]].map(id).sort((a, b) => a - b).join(','));
  return out.sort();
}

describe('classifyTriangles', () => {
  test('classes match each triangle\'s count of contour edges on every named shape', () => {
    for (const polygon of Object.values(named)) {
      const mesh = classifyTriangles(triangulatePolygon(polygon));
      const want = contourEdgeCounts(mesh).map((c) => (c >= 2 ? TriangleClass.terminal : c === 1 ? TriangleClass.sleeve : TriangleClass.junction));
      expect(Array.from(mesh.classes)).toEqual(want);
    }
  });

  test('a lone triangle is terminal; a 5-star has 5 terminals and 3 junctions', () => {
    expect(Array.from(classifyTriangles(triangulatePolygon(named.triangle)).classes)).toEqual([TriangleClass.terminal]);
    const star = classifyTriangles(triangulatePolygon(named['star 5'])).classes;
    expect(star.filter((c) => c === TriangleClass.terminal).length).toBe(5);
    expect(star.filter((c) => c === TriangleClass.junction).length).toBe(3);
  });

  test('property: classes match contour-edge counts on random blobs', () => {
    fc.assert(
      fc.property(arbitraryBlob(), (polygon) => {
        const mesh = classifyTriangles(triangulatePolygon(polygon));
        const counts = contourEdgeCounts(mesh);
        for (let t = 0; t < counts.length; t++) expect(mesh.classes[t]).toBe(counts[t] >= 2 ? 0 : counts[t] === 1 ? 1 : 2);
      }),
      { numRuns: 60, seed: 3 },
    );
  });
});

describe('checkTriMesh finds broken meshes', () => {
  const polygon = S.starPolygon(5);
  const fresh = () => {
    const m = triangulatePolygon(polygon);
    return { vertices: m.vertices.slice(), triangles: m.triangles.slice(), neighbors: m.neighbors.slice() };
  };
  test('an inverted triangle', () => {
    const m = fresh();
    [m.triangles[0], m.triangles[1]] = [m.triangles[1], m.triangles[0]];
    expect(checkTriMesh(m, polygon).join('\n')).toMatch(/inverted/);
  });
  test('an asymmetric neighbour', () => {
    const m = fresh();
    const e = m.neighbors.findIndex((u) => u >= 0);
    m.neighbors[e] = (m.neighbors[e] + 1) % (m.neighbors.length / 3);
    expect(checkTriMesh(m, polygon).join('\n')).toMatch(/asymmetric/);
  });
  test('a contour edge given a neighbour, and an interior edge given none', () => {
    const m = fresh();
    const e = m.neighbors.findIndex((u) => u >= 0);
    m.neighbors[e] = -1;
    expect(checkTriMesh(m, polygon).join('\n')).toMatch(/non-contour edge/);
  });
  test('a missing triangle: area, missing contour edges, not a tree', () => {
    const m = fresh();
    const cut = { vertices: m.vertices, triangles: m.triangles.slice(3), neighbors: m.neighbors.slice(3).map((u) => (u === 0 ? -1 : u > 0 ? u - 1 : u)) };
    const problems = checkTriMesh(cut, polygon).join('\n');
    expect(problems).toMatch(/areas sum/);
    expect(problems).toMatch(/triangles for 10 points/);
  });
  test('vertices that are not the polygon', () => {
    expect(checkTriMesh(fresh(), S.starPolygon(5, 101))).toContain('mesh vertices are not the polygon points');
  });
});
