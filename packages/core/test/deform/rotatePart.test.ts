import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { rotatePart } from '../../src/deform/rotatePart.ts';
import { poseMesh } from '../../src/deform/poseMesh.ts';
import { regionVertices } from '../../src/deform/regionVertices.ts';
import { legTriangles, yMesh } from '../pick/yMesh.ts';

const { mesh } = yMesh();
const region = new Uint32Array(legTriangles(0));
const moved = regionVertices(mesh.vertices.length / 2, mesh.triangles, region);

describe('rotatePart', () => {
  it('positive angles turn clockwise on screen: right of the pivot goes below it (y down)', () => {
    const out = rotatePart(new Float64Array([11, 5]), new Uint32Array([0, 0, 0]), new Uint32Array([0]), 10, 5, Math.PI / 2);
    expect(out[0]).toBeCloseTo(10, 12);
    expect(out[1]).toBeCloseTo(6, 12);
    const up = rotatePart(new Float64Array([10, 4]), new Uint32Array([0, 0, 0]), new Uint32Array([0]), 10, 5, Math.PI / 2);
    expect(up[0]).toBeCloseTo(11, 12); // above the pivot goes to its right
    expect(up[1]).toBeCloseTo(5, 12);
  });

  it('angle 0 is exactly the identity and 2π the identity within 1e-9; the input is not modified', () => {
    const before = Float64Array.from(mesh.vertices);
    expect(rotatePart(mesh.vertices, mesh.triangles, region, 3, 4, 0)).toEqual(mesh.vertices);
    const full = rotatePart(mesh.vertices, mesh.triangles, region, 3, 4, 2 * Math.PI);
    for (let i = 0; i < full.length; i++) expect(Math.abs(full[i] - mesh.vertices[i])).toBeLessThan(1e-9);
    expect(mesh.vertices).toEqual(before);
  });

  it('property: vertices outside the region are untouched, distances to the pivot are kept, the angle is the given one', () => {
    fc.assert(
      fc.property(fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), (px, py, angle) => {
        const out = rotatePart(mesh.vertices, mesh.triangles, region, px, py, angle);
        for (let v = 0; v < moved.length; v++) {
          const [x, y, x2, y2] = [mesh.vertices[2 * v], mesh.vertices[2 * v + 1], out[2 * v], out[2 * v + 1]];
          if (!moved[v]) {
            expect(x2).toBe(x);
            expect(y2).toBe(y);
            continue;
          }
          const r = Math.hypot(x - px, y - py);
          expect(Math.hypot(x2 - px, y2 - py)).toBeCloseTo(r, 9);
          if (r > 1e-3) {
            const turned = Math.atan2(y2 - py, x2 - px) - Math.atan2(y - py, x - px);
            const d = Math.atan2(Math.sin(turned - angle), Math.cos(turned - angle));
            expect(Math.abs(d)).toBeLessThan(1e-9 / r + 1e-12);
          }
        }
      }),
      { numRuns: 200 },
    );
  });

  it('the hinge: of the centre triangle (not in the region) the vertices shared with the leg move, the third stays', () => {
    const out = rotatePart(mesh.vertices, mesh.triangles, region, 0, 5, 0.7);
    const centre = [mesh.triangles[0], mesh.triangles[1], mesh.triangles[2]];
    const movedCorners = centre.filter((v) => out[2 * v] !== mesh.vertices[2 * v] || out[2 * v + 1] !== mesh.vertices[2 * v + 1]);
    expect(movedCorners.length).toBe(2);
  });

  it('throws on bad arguments', () => {
    expect(() => rotatePart(mesh.vertices, mesh.triangles, region, NaN, 0, 1)).toThrow(expect.objectContaining({ code: 'BAD_COORDINATES' }));
    expect(() => rotatePart(mesh.vertices, mesh.triangles, region, 0, 0, Infinity)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
    expect(() => rotatePart(mesh.vertices, mesh.triangles, new Uint32Array([99]), 0, 0, 1)).toThrow(expect.objectContaining({ code: 'BAD_ARGUMENT' }));
  });
});

describe('poseMesh', () => {
  // A chain along x: three unit-square cells; the "arm" = cells 1-2 (triangles 2..5), "forearm" = cell 2.
  const vertices = new Float64Array([0, 0, 0, 1, 1, 0, 1, 1, 2, 0, 2, 1, 3, 0, 3, 1]);
  const triangles = new Uint32Array([0, 2, 3, 0, 3, 1, 2, 4, 5, 2, 5, 3, 4, 6, 7, 4, 7, 5]);
  const arm = { region: new Uint32Array([2, 3, 4, 5]), pivotX: 1, pivotY: 0.5, angle: Math.PI / 2 };
  const forearm = { region: new Uint32Array([4, 5]), pivotX: 2, pivotY: 0.5, angle: Math.PI / 2 };

  it('a child after its parent turns about its carried pivot; children first gives the same pose', () => {
    const a = poseMesh(vertices, triangles, [arm, forearm]);
    const b = poseMesh(vertices, triangles, [forearm, arm]);
    for (let i = 0; i < a.length; i++) expect(a[i]).toBeCloseTo(b[i], 12);
    // Vertex 7 (3, 1): forearm +90° about (2, .5) -> (1.5, 1.5); arm +90° about (1, .5) -> (0, 1).
    expect(a[14]).toBeCloseTo(0, 12);
    expect(a[15]).toBeCloseTo(1, 12);
    // Vertex 0 never moves.
    expect([a[0], a[1]]).toEqual([0, 0]);
  });

  it('no rotations: a copy of the rest positions', () => {
    const out = poseMesh(vertices, triangles, []);
    expect(out).toEqual(vertices);
    expect(out).not.toBe(vertices);
  });
});
