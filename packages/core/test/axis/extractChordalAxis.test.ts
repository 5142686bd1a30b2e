import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { extractChordalAxis } from '../../src/axis/extractChordalAxis.ts';
import { checkAxis } from '../../src/check/checkAxis.ts';
import { TriangleClass, type ChordalAxis, type ClassifiedMesh, type Contour } from '../../src/types.ts';
import * as S from '../triangulate/shapes.ts';
import { arbitraryBlob, arbitraryStar } from '../triangulate/arbitraryPolygons.ts';
import { nonDelaunayEdges } from '../triangulate/meshChecks.ts';
import { axisDegrees } from './axisDegrees.ts';

function meshOf(polygon: Contour): ClassifiedMesh {
  return classifyTriangles(triangulatePolygon(polygon));
}

function countClass(mesh: ClassifiedMesh, c: TriangleClass): number {
  return mesh.classes.filter((x) => x === c).length;
}

function sortedPoints(axis: ChordalAxis): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i < axis.vertices.length; i += 2) out.push([axis.vertices[i], axis.vertices[i + 1]]);
  return out.sort((p, q) => p[0] - q[0] || p[1] - q[1]);
}

describe('extractChordalAxis: exact results on small shapes', () => {
  test('a lone triangle: its centroid, no edge, width = mean edge length', () => {
    const mesh = meshOf(S.polygonOf([[0, 0], [6, 0], [0, 6]]));
    for (const prune of [true, false]) {
      const axis = extractChordalAxis(mesh, { prune });
      expect(Array.from(axis.vertices)).toEqual([2, 2]);
      expect(axis.edges.length).toBe(0);
      expect(axis.vertexTriangles[0]).toBe(0);
      expect(axis.vertexWidths[0]).toBeCloseTo((12 + 6 * Math.SQRT2) / 3, 12);
    }
  });

  test('a square: one vertex at the middle of the diagonal, width = the diagonal', () => {
    const axis = extractChordalAxis(meshOf(S.polygonOf([[0, 0], [4, 0], [4, 4], [0, 4]])));
    expect(Array.from(axis.vertices)).toEqual([2, 2]);
    expect(axis.edges.length).toBe(0);
    expect(axis.vertexWidths[0]).toBeCloseTo(4 * Math.SQRT2, 12);
  });

  test('a 5-pointed star: 5 ends, 3 adjacent junctions sharing midpoints, sharp tips not pruned', () => {
    const mesh = meshOf(S.starPolygon(5));
    expect(countClass(mesh, TriangleClass.junction)).toBe(3);
    const axis = extractChordalAxis(mesh);
    expect(checkAxis(axis, mesh)).toEqual([]);
    // 7 interior edges + 3 junction centres, each shared midpoint once.
    expect(axis.vertices.length / 2).toBe(10);
    const { ends, branches } = axisDegrees(axis);
    expect(ends.length).toBe(5);
    expect(branches.length).toBe(3);
    // Ends are the midpoints of the arms' chords, at radius (100 + 40) / 2 · cos-ish from the centre.
    for (const v of ends) expect(Math.hypot(axis.vertices[2 * v] - 200, axis.vertices[2 * v + 1] - 200)).toBeLessThan(41);
    expect(Array.from(extractChordalAxis(mesh, { prune: false }).vertices)).toEqual(Array.from(axis.vertices));
  });

  test('a cross: exactly 4 ends and 1–2 branch points, also turned, scaled and shifted', () => {
    const transforms: ((x: number, y: number) => [number, number])[] = [
      (x, y) => [x, y],
      (x, y) => [-y + 1000, x],
      (x, y) => [2 * x, 2 * y],
      (x, y) => [x + 37, y - 11],
    ];
    for (const f of transforms) {
      const polygon = S.mapPolygon(S.crossPolygon(), f);
      const mesh = meshOf(polygon);
      const axis = extractChordalAxis(mesh);
      expect(checkAxis(axis, mesh)).toEqual([]);
      const { ends, branches } = axisDegrees(axis);
      expect(ends.length).toBe(4);
      expect(branches.length).toBeGreaterThanOrEqual(1);
      expect(branches.length).toBeLessThanOrEqual(2);
    }
  });

  for (const teeth of [2, 3, 4, 5]) {
    test(`a comb with ${teeth} teeth: one end per tooth plus the base's overhanging end`, () => {
      const mesh = meshOf(S.combPolygon(teeth));
      const axis = extractChordalAxis(mesh);
      expect(checkAxis(axis, mesh)).toEqual([]);
      expect(axisDegrees(axis).ends.length).toBe(teeth + 1);
    });
  }

  test('a stick figure: 5 ends (head, two hands, two feet)', () => {
    const mesh = meshOf(S.stickFigurePolygon());
    const axis = extractChordalAxis(mesh);
    expect(checkAxis(axis, mesh)).toEqual([]);
    const { ends } = axisDegrees(axis);
    const at = ends.map((v) => [axis.vertices[2 * v], axis.vertices[2 * v + 1]]);
    expect(at.length).toBe(5);
    // One end in each limb's outer half: head above y=80, hands beyond x<110 / x>290, feet below y=320.
    expect(at.filter(([, y]) => y < 80).length).toBe(1);
    expect(at.filter(([x]) => x < 110).length).toBe(1);
    expect(at.filter(([x]) => x > 290).length).toBe(1);
    expect(at.filter(([, y]) => y > 320).length).toBe(2);
  });

  test('an L: a path with 2 ends, one in each bar', () => {
    const mesh = meshOf(S.lPolygon());
    const axis = extractChordalAxis(mesh);
    expect(checkAxis(axis, mesh)).toEqual([]);
    const { ends, branches } = axisDegrees(axis);
    expect(ends.length).toBe(2);
    expect(branches.length).toBe(0);
  });

  test('a capsule: the axis covers the straight part and its ends stay in the caps', () => {
    const mesh = meshOf(S.capsulePolygon(100, 300, 200, 30, 4));
    const axis = extractChordalAxis(mesh);
    expect(checkAxis(axis, mesh)).toEqual([]);
    const xs = sortedPoints(axis).map(([x]) => x);
    expect(xs[0]).toBeLessThanOrEqual(100);
    expect(xs[xs.length - 1]).toBeGreaterThanOrEqual(300);
    for (const v of axisDegrees(axis).ends) {
      const x = axis.vertices[2 * v];
      expect(x < 100 || x > 300).toBe(true);
    }
  });

  test('a thin zigzag strip (no junction: a sausage): a path, both ends pruned but not eaten', () => {
    // Points on two lines only, so every triangle has a contour edge.
    const top = Array.from({ length: 11 }, (_, i) => [10 * i, 0] as [number, number]);
    const bottom = Array.from({ length: 10 }, (_, i) => [95 - 10 * i, 10] as [number, number]);
    const mesh = meshOf(S.polygonOf([...top, ...bottom]));
    expect(countClass(mesh, TriangleClass.junction)).toBe(0);
    const axis = extractChordalAxis(mesh);
    expect(checkAxis(axis, mesh)).toEqual([]);
    const { ends, branches } = axisDegrees(axis);
    expect([ends.length, branches.length]).toEqual([2, 0]);
    const xs = sortedPoints(axis).map(([x]) => x);
    expect(xs[0]).toBeLessThan(15);
    expect(xs[xs.length - 1]).toBeGreaterThan(85);
    const raw = extractChordalAxis(mesh, { prune: false });
    expect(raw.vertices.length / 2).toBe(mesh.triangles.length / 3 - 1);
  });

  test('a short hexagon without junction: both prunings stop at the same chord, one vertex at its midpoint', () => {
    const mesh = meshOf(S.polygonOf([[0, 5], [5, 0], [15, 0], [20, 5], [15, 10], [5, 10]]));
    expect(countClass(mesh, TriangleClass.junction)).toBe(0);
    const axis = extractChordalAxis(mesh);
    expect(Array.from(axis.vertices)).toEqual([10, 5]);
    expect(axis.edges.length).toBe(0);
    expect(checkAxis(axis, mesh)).toEqual([]);
  });
});

describe('extractChordalAxis: properties over random polygons', () => {
  const cases: [string, fc.Arbitrary<Contour>][] = [
    ['random stars', arbitraryStar()],
    ['random orthogonal blobs', arbitraryBlob()],
  ];
  for (const [name, arbitrary] of cases) {
    test(`${name}: pruned and raw axes are trees inside the polygon; pruned ⊂ raw; raw ends = terminals`, () => {
      fc.assert(
        fc.property(arbitrary, (polygon) => {
          const mesh = meshOf(polygon);
          const axis = extractChordalAxis(mesh);
          const raw = extractChordalAxis(mesh, { prune: false });
          expect(checkAxis(axis, mesh)).toEqual([]);
          expect(checkAxis(raw, mesh)).toEqual([]);
          const rawPoints = new Set(sortedPoints(raw).map((p) => p.join(',')));
          for (const p of sortedPoints(axis)) expect(rawPoints.has(p.join(','))).toBe(true);
          const junctions = countClass(mesh, TriangleClass.junction);
          const count = mesh.triangles.length / 3;
          if (junctions > 0) {
            expect(raw.vertices.length / 2).toBe(count - 1 + junctions);
            expect(axisDegrees(raw).ends.length).toBe(countClass(mesh, TriangleClass.terminal));
            expect(axisDegrees(axis).branches.length).toBeLessThanOrEqual(junctions);
          }
        }),
        { numRuns: 150, seed: 11 },
      );
    });
  }

  test('metamorphic: a random star turned 90°, scaled ×2 or shifted gives the mapped axis', () => {
    const transforms: ((x: number, y: number) => [number, number])[] = [
      (x, y) => [-y + 500, x],
      (x, y) => [2 * x, 2 * y],
      (x, y) => [x + 17, y + 230],
    ];
    fc.assert(
      fc.property(arbitraryStar(), fc.integer({ min: 0, max: 2 }), (polygon, which) => {
        const mesh = meshOf(polygon);
        if (nonDelaunayEdges(mesh, true) > 0) return; // cocircular: the CDT is not unique
        const f = transforms[which];
        const moved = meshOf(S.mapPolygon(polygon, f));
        const axis = extractChordalAxis(mesh);
        const movedAxis = extractChordalAxis(moved);
        expect(movedAxis.edges.length).toBe(axis.edges.length);
        const want = sortedPoints({ ...axis, vertices: S.mapPolygon({ points: axis.vertices }, f).points });
        const got = sortedPoints(movedAxis);
        expect(got.length).toBe(want.length);
        for (let i = 0; i < got.length; i++) {
          expect(got[i][0]).toBeCloseTo(want[i][0], 9);
          expect(got[i][1]).toBeCloseTo(want[i][1], 9);
        }
        expect(axisDegrees(movedAxis).ends.length).toBe(axisDegrees(axis).ends.length);
      }),
      { numRuns: 150, seed: 5 },
    );
  });
});

describe('checkAxis finds broken axes', () => {
  const mesh = meshOf(S.crossPolygon());
  const good = extractChordalAxis(mesh);
  test('a cycle', () => {
    const edges = Uint32Array.from([...good.edges, 0, good.vertices.length / 2 - 1]);
    expect(checkAxis({ ...good, edges }).join('\n')).toMatch(/not a tree/);
  });
  test('a disconnected vertex', () => {
    const edges = good.edges.slice(2);
    expect(checkAxis({ ...good, edges }).join('\n')).toMatch(/not connected/);
  });
  test('a vertex outside its triangle', () => {
    const vertices = good.vertices.slice();
    vertices[0] += 1000;
    expect(checkAxis({ ...good, vertices }, mesh).join('\n')).toMatch(/outside its triangle/);
  });
});

// Speed is measured by `npm run bench` (scripts/bench.ts), not by a timed test.
