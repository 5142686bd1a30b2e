// refineMesh on CDTs with holes: an annulus and the three kenney sprites whose hole the rig honours.
import { describe, it, expect } from 'vitest';
import { refineMesh } from '../../src/refine/refineMesh.ts';
import { checkDeformationMesh } from '../../src/refine/checkDeformationMesh.ts';
import { contourRings } from '../../src/refine/contourRings.ts';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { loadPicture, kenneyPath } from '../helpers/loadPicture.ts';
import type { Contour, TriMesh } from '../../src/types.ts';
import { insidePolygon } from '../helpers/insidePolygon.ts';

/** A regular n-gon of radius r about (cx, cy); `clockwise` (on screen) flips the order. */
function ngon(n: number, r: number, cx: number, cy: number, clockwise: boolean): Contour {
  const points = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const a = ((clockwise ? -1 : 1) * 2 * Math.PI * i) / n;
    points[2 * i] = cx + r * Math.cos(a);
    points[2 * i + 1] = cy + r * Math.sin(a);
  }
  return { points };
}

/** Vertices strictly inside a hole, and triangles whose centroid is inside one. */
function inHoles(mesh: TriMesh, holes: readonly Contour[]): { vertices: number; triangles: number } {
  const { vertices: v, triangles: t } = mesh;
  let vertices = 0;
  let triangles = 0;
  for (const hole of holes) {
    for (let i = 0; i < v.length; i += 2) if (insidePolygon(hole.points, v[i], v[i + 1]) && !onRing(hole.points, v[i], v[i + 1])) vertices++;
    for (let k = 0; k < t.length; k += 3) {
      const x = (v[2 * t[k]] + v[2 * t[k + 1]] + v[2 * t[k + 2]]) / 3;
      const y = (v[2 * t[k] + 1] + v[2 * t[k + 1] + 1] + v[2 * t[k + 2] + 1]) / 3;
      if (insidePolygon(hole.points, x, y)) triangles++;
    }
  }
  return { vertices, triangles };
}

/** Smallest angle in degrees over triangles that have a vertex added by the refinement (id ≥ `from`). */
function minAngle(mesh: TriMesh, from: number): number {
  const { vertices: v, triangles: t } = mesh;
  let least = 180;
  for (let k = 0; k < t.length; k += 3) {
    if (t[k] < from && t[k + 1] < from && t[k + 2] < from) continue;
    for (let c = 0; c < 3; c++) {
      const [a, b, d] = [t[k + c], t[k + ((c + 1) % 3)], t[k + ((c + 2) % 3)]];
      const [ux, uy, wx, wy] = [v[2 * b] - v[2 * a], v[2 * b + 1] - v[2 * a + 1], v[2 * d] - v[2 * a], v[2 * d + 1] - v[2 * a + 1]];
      least = Math.min(least, (Math.abs(Math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)) * 180) / Math.PI);
    }
  }
  return least;
}

function onRing(points: Float64Array, x: number, y: number): boolean {
  const n = points.length >> 1;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const ex = points[2 * i] - points[2 * j];
    const ey = points[2 * i + 1] - points[2 * j + 1];
    const px = x - points[2 * j];
    const py = y - points[2 * j + 1];
    const s = (px * ex + py * ey) / (ex * ex + ey * ey);
    if (s >= -1e-9 && s <= 1 + 1e-9 && Math.abs(ex * py - ey * px) <= 1e-9 * Math.hypot(ex, ey)) return true;
  }
  return false;
}

describe('refineMesh with holes', () => {
  it('an annulus: rings [0, 48, 72], valid mesh with one hole, nothing in the hole, area = outer − inner', () => {
    const outer = ngon(48, 100, 200, 200, false);
    const hole = ngon(24, 40, 200, 200, true);
    const cdt = triangulatePolygon(outer, [hole]);
    expect(Array.from(contourRings(cdt))).toEqual([0, 48, 72]);
    for (const density of [0.7, 1, 2]) {
      const mesh = refineMesh(cdt, { density });
      expect(checkDeformationMesh(mesh, cdt)).toEqual([]);
      expect(inHoles(mesh, [hole])).toEqual({ vertices: 0, triangles: 0 });
      expect(minAngle(mesh, 72)).toBeGreaterThanOrEqual(20);
      // The interior points must fill the ring itself, not only its outline.
      expect(mesh.vertices.length / 2 - mesh.boundaryVertexCount).toBeGreaterThan(20 * density * density);
    }
  });

  it('an annulus with the hole given counter-clockwise, and two holes, work alike', () => {
    const outer = ngon(40, 100, 0, 0, true);
    const left = ngon(12, 25, -45, 0, false);
    const right = ngon(16, 25, 45, 0, true);
    const cdt = triangulatePolygon(outer, [left, right]);
    expect(Array.from(contourRings(cdt))).toEqual([0, 40, 52, 68]);
    const mesh = refineMesh(cdt, { density: 1.5 });
    expect(checkDeformationMesh(mesh, cdt)).toEqual([]);
    expect(inHoles(mesh, [left, right])).toEqual({ vertices: 0, triangles: 0 });
  });

  it('checkDeformationMesh catches a mesh that fills the hole (a refinement of the filled outline)', () => {
    const outer = ngon(48, 100, 200, 200, false);
    const hole = ngon(24, 40, 200, 200, true);
    const filled = refineMesh(triangulatePolygon(outer));
    expect(checkDeformationMesh(filled, triangulatePolygon(outer, [hole])).length).toBeGreaterThan(0);
  });

  for (const name of ['adventurer_jump', 'player_walk1', 'soldier_walk1']) {
    it(`${name} with holes: valid mesh, one loop per ring, no vertex or triangle in a hole`, async () => {
      const rig = buildRig(await loadPicture(kenneyPath(name)), { holes: true, openContacts: false });
      expect(rig.holes.length).toBeGreaterThan(0);
      const starts = contourRings(rig.mesh);
      expect(starts.length - 1).toBe(1 + rig.holes.length);
      expect(starts[1]).toBe(rig.polygon.points.length / 2);
      const mesh = refineMesh(rig.mesh);
      expect(checkDeformationMesh(mesh, rig.mesh)).toEqual([]);
      expect(inHoles(mesh, rig.holes)).toEqual({ vertices: 0, triangles: 0 });
      // Measured 13.4° (adventurer_jump), 19.5°, 18.1°: below the 20° of filled outlines because the band
      // between a hole and the outline is only a few spacings wide, where the margin leaves odd-sized gaps.
      expect(minAngle(mesh, rig.mesh.vertices.length / 2)).toBeGreaterThanOrEqual(13);
    });
  }
});
