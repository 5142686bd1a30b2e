// The deformation mesh's density is its own parameter: its spacing comes from the shape (area, mean width), not from
// how finely the contour polygon happens to be sampled, so changing the polygon's detail (or removing a cap on its
// edge length) leaves the mesh's resolution alone.
import { describe, expect, it } from 'vitest';
import { meshSpacing } from '../../src/refine/meshSpacing.ts';
import { refineMesh } from '../../src/refine/refineMesh.ts';
import { checkDeformationMesh } from '../../src/refine/checkDeformationMesh.ts';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { simplifyContour } from '../../src/polygon/simplifyContour.ts';
import { traceContours } from '../../src/contour/traceContours.ts';
import { drawingPath, loadMask } from '../helpers/loadPicture.ts';
import { kenneyMask } from '../contour/kenneyMask.ts';
import { capsulePolygon, polygonOf } from '../triangulate/shapes.ts';

describe('meshSpacing', () => {
  it('is clamp(min(√A / 28, w / 3), 1, 8) / density on rectangles (w = 2A / P)', () => {
    // 280 × 70: √A / 28 = 5, w / 3 = 2·19600 / 700 / 3 = 18.67 → 5.
    const wide = triangulatePolygon(polygonOf([[0, 0], [280, 0], [280, 70], [0, 70]]));
    expect(meshSpacing(wide, 1).spacing).toBeCloseTo(5, 12);
    expect(meshSpacing(wide, 2).spacing).toBeCloseTo(2.5, 12);
    expect(meshSpacing(wide, 1).area).toBeCloseTo(19600, 9);
    // 300 × 6: √A / 28 = √1800 / 28 = 1.52, w / 3 = 3600 / 612 / 3 = 1.96 → 1.52.
    const thin = triangulatePolygon(polygonOf([[0, 0], [300, 0], [300, 6], [0, 6]]));
    expect(meshSpacing(thin, 1).spacing).toBeCloseTo(Math.sqrt(1800) / 28, 12);
    // 1000 × 1000: √A / 28 = 35.7 → the 8 px cap.
    const big = triangulatePolygon(polygonOf([[0, 0], [1000, 0], [1000, 1000], [0, 1000]]));
    expect(meshSpacing(big, 1).spacing).toBe(8);
    // 20 × 20: 0.71 → the 1 px floor.
    const small = triangulatePolygon(polygonOf([[0, 0], [20, 0], [20, 20], [0, 20]]));
    expect(meshSpacing(small, 1).spacing).toBe(1);
  });

  it('a thin rectangle: the mean width rules (three rows of triangles across)', () => {
    // 2000 × 12: √A / 28 = √24000 / 28 = 5.53, w / 3 = 48000 / 4024 / 3 = 3.98 → 3.98.
    const bar = triangulatePolygon(polygonOf([[0, 0], [2000, 0], [2000, 12], [0, 12]]));
    expect(meshSpacing(bar, 1).spacing).toBeCloseTo((2 * 24000) / 4024 / 3, 12);
  });

  it('does not follow the contour polygon’s sampling: the same drawing or sprite at three details', async () => {
    const outlines = [traceContours(await loadMask(drawingPath('char1', 'mask.png'))).outer, traceContours(await kenneyMask('player_stand')).outer];
    for (const outline of outlines) {
      const meshes = [0.25, 0.5, 0.75].map((detail) => {
        const cdt = triangulatePolygon(simplifyContour(outline, { detail }));
        return { cdt, points: cdt.vertices.length / 2, mesh: refineMesh(cdt) };
      });
      // The polygons' edge lengths differ by √2 from one detail to the next (2 from 0.25 to 0.75)…
      expect(meshes[2].points / meshes[0].points).toBeGreaterThan(1.8);
      // …the meshes' spacing by a few percent (the polygons' area and perimeter), their vertex count by ~10 %.
      const spacings = meshes.map((m) => m.mesh.spacing);
      expect(Math.max(...spacings) / Math.min(...spacings)).toBeLessThan(1.05);
      const counts = meshes.map((m) => m.mesh.vertices.length / 2 - m.mesh.boundaryVertexCount);
      expect(Math.max(...counts) / Math.min(...counts)).toBeLessThan(1.15);
      for (const m of meshes) expect(checkDeformationMesh(m.mesh, m.cdt)).toEqual([]);
    }
  });

  it('a capsule scaled ×2 keeps its vertex count (below the cap)', () => {
    const one = refineMesh(triangulatePolygon(capsulePolygon(100, 200, 200, 20, 4)));
    const two = refineMesh(triangulatePolygon(capsulePolygon(200, 400, 400, 40, 8)));
    const inner = (m: typeof one) => m.vertices.length / 2 - m.boundaryVertexCount;
    expect(two.spacing / one.spacing).toBeCloseTo(2, 9);
    expect(Math.abs(inner(two) / inner(one) - 1)).toBeLessThan(0.05);
  });
});

describe('refineMesh on polygons with long edges', () => {
  it('a star whose edges are ~60 spacings long (split points collinear up to rounding) still meshes', () => {
    // fast-check's counterexample: at this density Constrainautor fails on the finely split contour, and the
    // contour is split half as finely instead.
    const star = polygonOf([
      [220, 200], [266.9375, 206.84375], [246.40625, 213.15625], [225.1875, 211.59375], [327.53125, 278.96875], [315.984375, 295.109375],
      [215.109375, 216.828125], [212.65625, 220.671875], [207.421875, 218.578125], [204.28125, 219.53125], [201.8125, 219.921875],
      [199.140625, 219.984375], [195.65625, 219.515625], [193.109375, 218.78125], [189.453125, 217], [187.609375, 215.703125],
      [184.71875, 212.90625], [91.46875, 274.171875], [173.359375, 214.46875], [152.828125, 219.71875], [143.015625, 216.859375],
      [116.46875, 213.46875], [154.9375, 201.84375], [175.25, 196.453125], [181.109375, 193.40625], [178.21875, 187.25],
      [82.53125, 106.71875], [99.046875, 89.046875], [168.703125, 152.875], [186.59375, 174.375], [144.359375, 60.71875],
      [187, 127.046875], [197.46875, 144.625], [204.5, 170.390625], [237.53125, 54.8125], [207.890625, 178.71875],
      [226.25, 146.5625], [210.78125, 183.15625], [213.359375, 185.125], [311.046875, 99.15625], [263.078125, 157.84375],
      [286.40625, 155.984375], [315.1875, 155.421875], [219.71875, 196.703125],
    ]);
    const cdt = triangulatePolygon(star);
    for (const density of [2.3085897654989376, 2.35, 2.45]) {
      const mesh = refineMesh(cdt, { density });
      expect(checkDeformationMesh(mesh, cdt)).toEqual([]);
      expect(mesh.spacing).toBeCloseTo(meshSpacing(cdt, density).spacing, 12);
    }
  });
});
