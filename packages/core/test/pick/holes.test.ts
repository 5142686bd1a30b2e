// Picking on shapes with holes: the loop round a hole is cut so that the paper's region flood stays one side.
import { describe, it, expect } from 'vitest';
import { buildRig } from '../../src/pipeline/buildRig.ts';
import { pickPart } from '../../src/pick/pickPart.ts';
import { findLoopCuts } from '../../src/pick/findLoopCuts.ts';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { checkTriMesh } from '../../src/check/checkTriMesh.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { paintShapes, type Capsule } from '../helpers/paintShapes.ts';
import type { ClassifiedMesh, Contour } from '../../src/types.ts';

/** A figure whose left arm is bent with its hand on the hip: the arm and the body close a hole. */
const parts: Record<string, Capsule> = {
  head: [200, 70, 200, 70, 38],
  body: [200, 110, 200, 250, 34],
  upperArm: [196, 140, 110, 200, 12],
  forearm: [110, 200, 176, 248, 12],
  rightArm: [200, 140, 340, 190, 14],
  leftLeg: [190, 240, 130, 370, 16],
  rightLeg: [210, 240, 270, 370, 16],
};
const picture = paintShapes({ width: 400, height: 400, capsules: Object.values(parts) });

function capsuleDistance([x1, y1, x2, y2, r]: Capsule, x: number, y: number): number {
  const dx = x2 - x1;
  const dy = y2 - y1;
  const l2 = dx * dx + dy * dy;
  const s = l2 > 0 ? Math.max(0, Math.min(1, ((x - x1) * dx + (y - y1) * dy) / l2)) : 0;
  return Math.hypot(x1 + s * dx - x, y1 + s * dy - y) - r;
}

function centroidOf(mesh: ClassifiedMesh, t: number): [number, number] {
  const { vertices: v, triangles: tr } = mesh;
  return [
    (v[2 * tr[3 * t]] + v[2 * tr[3 * t + 1]] + v[2 * tr[3 * t + 2]]) / 3,
    (v[2 * tr[3 * t] + 1] + v[2 * tr[3 * t + 1] + 1] + v[2 * tr[3 * t + 2] + 1]) / 3,
  ];
}

const cycles = (s: { bones: Uint32Array; jointKinds: Uint8Array }) => s.bones.length / 2 - s.jointKinds.length + 1;

describe('an arm on the hip (one hole)', () => {
  const rig = buildRig(picture, { holes: true });

  it('the CDT honours the hole and the skeleton has one loop round it', () => {
    expect(rig.holes).toHaveLength(1);
    expect(checkTriMesh(rig.mesh, rig.polygon, rig.holes)).toEqual([]);
    expect(checkSkeleton(rig.skeleton, { axis: rig.axis, mesh: rig.mesh, allowCycles: true })).toEqual([]);
    expect(cycles(rig.skeleton)).toBe(1);
    expect(rig.loopCuts).toHaveLength(0); // nothing asked: picking cuts the loop itself
  });

  for (const [where, x, y] of [['upper arm', 150, 170], ['forearm, near the elbow', 125, 212]] as const) {
    it(`a click on the ${where} moves the arm only: no body, leg, head or other arm triangle`, () => {
      const part = pickPart(rig.skeleton, rig.mesh, x, y);
      expect(part.fallback).toBe(false);
      expect(part.triangles.length).toBeGreaterThan(20);
      for (const t of part.triangles) {
        const [cx, cy] = centroidOf(rig.mesh, t);
        const arm = Math.min(capsuleDistance(parts.upperArm, cx, cy), capsuleDistance(parts.forearm, cx, cy));
        expect(arm, `triangle ${t} at ${cx.toFixed(1)}, ${cy.toFixed(1)}`).toBeLessThan(3);
        expect(capsuleDistance(parts.body, cx, cy)).toBeGreaterThan(-6);
      }
      // The elbow's triangles are in it.
      const elbow = part.triangles.some((t) => Math.hypot(centroidOf(rig.mesh, t)[0] - 110, centroidOf(rig.mesh, t)[1] - 200) < 12);
      expect(elbow).toBe(true);
    });
  }

  it('with holes off the hole is triangulated over: the CDT is the outer polygon only', () => {
    const filled = buildRig(picture, { holes: false });
    expect(filled.holes).toEqual([]);
    expect(filled.mesh.triangles.length / 3).toBe(filled.polygon.points.length / 2 - 2);
    expect(cycles(filled.skeleton)).toBe(0);
  });

  it('a loop cut where the user says: the chord nearest the point, and the pick respects it', () => {
    // Cut the forearm just before the hand on the hip, instead of where picking would.
    const at = Float64Array.from([152, 230]);
    const cut = buildRig(picture, { holes: true, loopCuts: at });
    expect(cut.loopCuts).toHaveLength(2);
    const [a, b] = cut.loopCuts;
    const v = cut.mesh.vertices;
    const [ex, ey] = [v[2 * b] - v[2 * a], v[2 * b + 1] - v[2 * a + 1]];
    const s = Math.max(0, Math.min(1, ((152 - v[2 * a]) * ex + (230 - v[2 * a + 1]) * ey) / (ex * ex + ey * ey)));
    expect(Math.hypot(v[2 * a] + s * ex - 152, v[2 * a + 1] + s * ey - 230)).toBeLessThan(12); // the nearest chord on the loop (the dual cycle), not any chord
    // With that cut, a click on the upper arm moves the whole arm: the region stops at the cut.
    const part = pickPart(cut.skeleton, cut.mesh, 150, 170, cut.loopCuts);
    expect(part.triangles.some((t) => capsuleDistance(parts.forearm, ...centroidOf(cut.mesh, t)) < 0 && centroidOf(cut.mesh, t)[0] > 135)).toBe(true);
    for (const t of part.triangles) {
      const [cx, cy] = centroidOf(cut.mesh, t);
      expect(Math.min(capsuleDistance(parts.upperArm, cx, cy), capsuleDistance(parts.forearm, cx, cy))).toBeLessThan(3);
    }
  });
});

describe('findLoopCuts', () => {
  const circle = (n: number, r: number, cx: number, cy: number): Contour => ({
    points: Float64Array.from(Array.from({ length: n }, (_, i) => [cx + r * Math.cos(0.1 + (2 * Math.PI * i) / n), cy + r * Math.sin(0.1 + (2 * Math.PI * i) / n)]).flat()),
  });

  it('nothing to cut without holes', () => {
    expect(findLoopCuts(classifyTriangles(triangulatePolygon(circle(30, 50, 100, 100))))).toEqual(new Uint32Array(0));
  });

  it('one cut per hole, at the thinnest place of the loop (a ring whose hole is off centre: the thin side)', () => {
    const outer = circle(48, 80, 200, 200);
    const hole = circle(24, 40, 235, 200); // the ring is 5 px thick on the right, 75 px on the left
    const mesh = classifyTriangles(triangulatePolygon(outer, [hole]));
    const cuts = findLoopCuts(mesh);
    expect(cuts).toHaveLength(2);
    const x = (mesh.vertices[2 * cuts[0]] + mesh.vertices[2 * cuts[1]]) / 2;
    expect(x).toBeGreaterThan(270);
    // The shortest interior edge of the mesh that lies on the loop is the cut: every other chord is at least as long.
    const length = Math.hypot(mesh.vertices[2 * cuts[0]] - mesh.vertices[2 * cuts[1]], mesh.vertices[2 * cuts[0] + 1] - mesh.vertices[2 * cuts[1] + 1]);
    for (let h = 0; h < mesh.neighbors.length; h++) {
      if (mesh.neighbors[h] < 0) continue;
      const a = mesh.triangles[h];
      const b = mesh.triangles[h % 3 === 2 ? h - 2 : h + 1];
      expect(Math.hypot(mesh.vertices[2 * a] - mesh.vertices[2 * b], mesh.vertices[2 * a + 1] - mesh.vertices[2 * b + 1])).toBeGreaterThanOrEqual(length - 1e-9);
    }
    // Asked to cut near the thick side, it cuts there.
    const near = findLoopCuts(mesh, Float64Array.from([150, 200]));
    expect((mesh.vertices[2 * near[0]] + mesh.vertices[2 * near[1]]) / 2).toBeLessThan(200);
  });

  it('two holes: two cuts; cutting them leaves the triangle adjacency a spanning tree', () => {
    const outer: Contour = { points: Float64Array.from([0, 0, 300, 0, 300, 100, 0, 100]) };
    const mesh = classifyTriangles(triangulatePolygon(outer, [circle(12, 25, 75, 50), circle(9, 20, 220, 50)]));
    const cuts = findLoopCuts(mesh);
    expect(cuts).toHaveLength(4);
    const cut = new Set([`${cuts[0]},${cuts[1]}`, `${cuts[1]},${cuts[0]}`, `${cuts[2]},${cuts[3]}`, `${cuts[3]},${cuts[2]}`]);
    let kept = 0;
    for (let h = 0; h < mesh.neighbors.length; h++) {
      const a = mesh.triangles[h];
      const b = mesh.triangles[h % 3 === 2 ? h - 2 : h + 1];
      if (mesh.neighbors[h] >= 0 && !cut.has(`${a},${b}`)) kept++;
    }
    expect(kept / 2).toBe(mesh.triangles.length / 3 - 1);
  });
});
