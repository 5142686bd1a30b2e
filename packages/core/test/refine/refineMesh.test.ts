import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { refineMesh } from '../../src/refine/refineMesh.ts';
import { checkDeformationMesh } from '../../src/refine/checkDeformationMesh.ts';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { isHoneError } from '../../src/errors.ts';
import { arbitraryBlob, arbitraryStar } from '../triangulate/arbitraryPolygons.ts';
import { capsulePolygon, combPolygon, stickFigurePolygon } from '../triangulate/shapes.ts';
import { loadPicture, drawingPath, kenneyPath, kenneyNames } from '../helpers/loadPicture.ts';
import type { TriMesh } from '../../src/types.ts';

/** Smallest angle in degrees over triangles that have at least one vertex at or above `from`. */
function minAngle(mesh: TriMesh, from: number): number {
  const { vertices: v, triangles: t } = mesh;
  let least = 180;
  for (let k = 0; k < t.length; k += 3) {
    if (t[k] < from && t[k + 1] < from && t[k + 2] < from) continue;
    for (let c = 0; c < 3; c++) {
      const a = t[k + c];
      const b = t[k + ((c + 1) % 3)];
      const d = t[k + ((c + 2) % 3)];
      const ux = v[2 * b] - v[2 * a];
      const uy = v[2 * b + 1] - v[2 * a + 1];
      const wx = v[2 * d] - v[2 * a];
      const wy = v[2 * d + 1] - v[2 * a + 1];
      least = Math.min(least, (Math.abs(Math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)) * 180) / Math.PI);
    }
  }
  return least;
}

describe('refineMesh', () => {
  it('a capsule: valid, contour ids kept, interior triangles well shaped (min angle ≥ 20°)', () => {
    const polygon = capsulePolygon();
    const cdt = triangulatePolygon(polygon);
    const mesh = refineMesh(cdt);
    expect(checkDeformationMesh(mesh, cdt)).toEqual([]);
    expect(Array.from(mesh.vertices.subarray(0, polygon.points.length))).toEqual(Array.from(polygon.points));
    expect(mesh.vertices.length / 2).toBeGreaterThan(mesh.boundaryVertexCount + 50);
    expect(minAngle(mesh, polygon.points.length / 2)).toBeGreaterThanOrEqual(20);
  });

  it('density scales the interior vertex count as density² (within 25 %) and splits contour edges when finer', () => {
    const cdt = triangulatePolygon(stickFigurePolygon());
    const one = refineMesh(cdt, { density: 1 });
    const two = refineMesh(cdt, { density: 2 });
    const inner = (m: typeof one) => m.vertices.length / 2 - m.boundaryVertexCount;
    expect(inner(two) / inner(one)).toBeGreaterThan(3);
    expect(inner(two) / inner(one)).toBeLessThan(5);
    expect(two.boundaryVertexCount).toBeGreaterThan(one.boundaryVertexCount);
    expect(checkDeformationMesh(two, cdt)).toEqual([]);
    expect(minAngle(two, cdt.vertices.length / 2)).toBeGreaterThanOrEqual(20);
  });

  it('property: random stars and blobs at random densities give valid meshes linked to their CDT', () => {
    fc.assert(
      fc.property(fc.oneof(arbitraryStar(), arbitraryBlob()), fc.double({ min: 0.5, max: 2.5, noNaN: true }), (polygon, density) => {
        const cdt = triangulatePolygon(polygon);
        const mesh = refineMesh(cdt, { density });
        expect(checkDeformationMesh(mesh, cdt)).toEqual([]);
      }),
      { numRuns: 60 },
    );
  });

  it('a comb (narrow teeth): no interior point closer than half a spacing to the contour breaks it', () => {
    const cdt = triangulatePolygon(combPolygon(6));
    expect(checkDeformationMesh(refineMesh(cdt, { density: 1.5 }), cdt)).toEqual([]);
  });

  it('rejects a bad density and an over-large mesh with BAD_ARGUMENT', () => {
    const cdt = triangulatePolygon(capsulePolygon());
    for (const density of [0, -1, NaN, 21]) {
      expect(() => refineMesh(cdt, { density })).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    }
    try {
      refineMesh(cdt, { density: 10, maxVertices: 1000 });
      expect.unreachable();
    } catch (error) {
      expect(isHoneError(error) && error.code).toBe('BAD_ARGUMENT');
    }
  });

  it('on the shared pictures: valid, area equals the polygon, each vertex inside its CDT triangle; 20k vertices possible', async () => {
    const paths = [drawingPath('char1', 'texture.png'), drawingPath('char4', 'texture.png'), ...kenneyNames.map(kenneyPath)];
    for (const path of paths) {
      const rig = buildRig(await loadPicture(path));
      const mesh = refineMesh(rig.mesh);
      expect(checkDeformationMesh(mesh, rig.mesh), path).toEqual([]);
      // Triangles touching an added point (the contour CDT’s vertices, outer and holes, come first): ≥ 20°, except
      // beside a hole or the bridge that opened it (`openContactHoles`): the sprites' holes are tiny gaps (6–20 px²,
      // edges of ~1 px at spacing 2.3 px: 15–17°; the bridge is 2 px wide: 16°) that refineMesh does not refine towards.
      expect(minAngle(mesh, rig.mesh.vertices.length / 2), path).toBeGreaterThanOrEqual(rig.contours.holes.length > 0 ? 12 : 20);
    }
    const rig = buildRig(await loadPicture(drawingPath('char1', 'texture.png')));
    const large = refineMesh(rig.mesh, { density: 2.7 });
    expect(large.vertices.length / 2).toBeGreaterThan(19000);
    expect(checkDeformationMesh(large, rig.mesh)).toEqual([]);
  });
});
