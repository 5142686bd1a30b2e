import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { pickPart } from '../../src/pick/pickPart.ts';
import { locateTriangle } from '../../src/pick/locateTriangle.ts';
import { JointKind, type ClassifiedMesh, type Skeleton } from '../../src/types.ts';
import { isHoneError } from '../../src/errors.ts';
import { centroid, componentOf, meshFromPolygon, resample, stickFigure } from './meshHelpers.ts';
import { handSkeleton, legLength, legTriangles, yMesh } from './yMesh.ts';

const { end, branch } = JointKind;
const y = yMesh();
const at = (k: number, d: number, side = 0): [number, number] => [
  y.midpoints[k][0] + y.normals[k][0] * d - y.normals[k][1] * side,
  y.midpoints[k][1] + y.normals[k][1] * d + y.normals[k][0] * side,
];
/** Centre (branch, triangle 0) joined to a tip 27 px out along each leg (triangle unknown: located). */
const ySkeleton = handSkeleton([y.centre, at(0, 27), at(1, 27), at(2, 27)], [branch, end, end, end], [0, -1, -1, -1], [[0, 1], [0, 2], [0, 3]]);
const all = (mesh: ClassifiedMesh) => Array.from({ length: mesh.triangles.length / 3 }, (_, t) => t);

/** Brute-force triangle containing a point (independent of locateTriangle). */
function containing(mesh: ClassifiedMesh, px: number, py: number): number {
  for (let t = 0; t < mesh.triangles.length / 3; t++) {
    const p = [0, 1, 2].map((k) => [mesh.vertices[2 * mesh.triangles[3 * t + k]], mesh.vertices[2 * mesh.triangles[3 * t + k] + 1]]);
    const s = [0, 1, 2].map((k) => {
      const [ax, ay] = p[k];
      const [bx, by] = p[(k + 1) % 3];
      return Math.sign((bx - ax) * (py - ay) - (by - ay) * (px - ax));
    });
    if (s.every((v) => v >= 0) || s.every((v) => v <= 0)) return t;
  }
  return -1;
}

describe('pickPart on a hand-made Y mesh', () => {
  it('a click near a tip picks that leg, pivots at the centre and moves exactly the leg', () => {
    for (let k = 0; k < 3; k++) {
      const [px, py] = at(k, 24, 1.5);
      const part = pickPart(ySkeleton, y.mesh, px, py);
      expect(part).toMatchObject({ bone: k, pivotJoint: 0, tipJoint: k + 1, fallback: false });
      expect(Array.from(part.triangles)).toEqual(legTriangles(k));
    }
  });

  it('a click near the centre pivots at the tip: everything but the tip triangle moves (the centre triangle too)', () => {
    const [px, py] = at(1, 2, -1);
    const part = pickPart(ySkeleton, y.mesh, px, py);
    expect(part).toMatchObject({ bone: 1, pivotJoint: 2, tipJoint: 0, fallback: false });
    const tipTriangle = containing(y.mesh, ...at(1, 27));
    expect(tipTriangle).toBeGreaterThan(0);
    expect(Array.from(part.triangles)).toEqual(all(y.mesh).filter((t) => t !== tipTriangle));
  });

  it('given jointTriangles and located ones agree', () => {
    const tris = [0, 1, 2, 3].map((j) => containing(y.mesh, ySkeleton.joints[2 * j], ySkeleton.joints[2 * j + 1]));
    const given = { ...ySkeleton, jointTriangles: new Int32Array(tris) };
    for (const [px, py] of [at(0, 20, 2), at(2, 3, -2), at(1, 15, 0)]) {
      expect(pickPart(given, y.mesh, px, py)).toEqual(pickPart(ySkeleton, y.mesh, px, py));
    }
  });

  it('pivot and tip in one triangle: the region is the subtree beyond the edge the bone points through', () => {
    const inner = [y.centre[0] + (y.midpoints[2][0] - y.centre[0]) * 0.6, y.centre[1] + (y.midpoints[2][1] - y.centre[1]) * 0.6];
    const skeleton = handSkeleton([y.centre, inner], [branch, end], [0, 0], [[0, 1]]);
    const part = pickPart(skeleton, y.mesh, y.centre[0] + (inner[0] - y.centre[0]) * 0.9 + 0.2, y.centre[1] + (inner[1] - y.centre[1]) * 0.9);
    expect(part).toMatchObject({ pivotJoint: 0, tipJoint: 1, fallback: false });
    expect(Array.from(part.triangles)).toEqual(legTriangles(2));
  });

  it('pivot and tip in one triangle whose facing edge is on the contour: nothing moves', () => {
    const last = legTriangles(0)[5]; // the outer triangle of leg 0's last quad, with the outer rung edge
    const [cx, cy] = centroid(y.mesh, last);
    const skeleton = handSkeleton([[cx, cy], [cx + y.normals[0][0], cy + y.normals[0][1]]], [branch, end], [last, last], [[0, 1]]);
    const part = pickPart(skeleton, y.mesh, cx + y.normals[0][0] * 0.8 + 0.1, cy + y.normals[0][1] * 0.8);
    expect(part.pivotJoint).toBe(0);
    expect(part.triangles.length).toBe(0);
  });
});

describe('pickPart: choosing the bone', () => {
  // Bone 0 along the x axis; bone 1 a long vertical bone at x = 20. Mesh irrelevant to the choice.
  const skeleton = handSkeleton([[0, 0], [10, 0], [20, -100], [20, 100]], [end, end, end, end], [-1, -1, -1, -1], [[0, 1], [2, 3]]);

  it('takes a candidate by the two dot products even when a non-candidate is nearer', () => {
    // (11, 3) is 3.2 from bone 0's end but its foot falls past B; bone 1 is a candidate at distance 9.
    expect(pickPart(skeleton, y.mesh, 11, 3)).toMatchObject({ bone: 1, fallback: false });
  });

  it('among candidates takes the shortest perpendicular', () => {
    expect(pickPart(skeleton, y.mesh, 5, 4)).toMatchObject({ bone: 0, fallback: false });
    expect(pickPart(skeleton, y.mesh, 5, 16)).toMatchObject({ bone: 1, fallback: false });
  });

  it('the dot-product tests include the feet at the ends (≥ 0)', () => {
    expect(pickPart(skeleton, y.mesh, 10, 5)).toMatchObject({ bone: 0, fallback: false });
    expect(pickPart(skeleton, y.mesh, 0, -5)).toMatchObject({ bone: 0, fallback: false });
  });

  it('pivot = the end farther from the click', () => {
    expect(pickPart(skeleton, y.mesh, 8, 1)).toMatchObject({ bone: 0, pivotJoint: 0, tipJoint: 1 });
    expect(pickPart(skeleton, y.mesh, 2, 1)).toMatchObject({ bone: 0, pivotJoint: 1, tipJoint: 0 });
    expect(pickPart(skeleton, y.mesh, 24, 90)).toMatchObject({ bone: 1, pivotJoint: 2, tipJoint: 3 });
  });

  it('at an exact tie the pivot is the joint that is not an end', () => {
    const s = handSkeleton([[0, 0], [10, 0]], [end, branch], [-1, -1], [[0, 1]]);
    expect(pickPart(s, y.mesh, 5, 2)).toMatchObject({ pivotJoint: 1, tipJoint: 0 });
  });

  it('with no candidate falls back to the nearest bone and says so', () => {
    const short = handSkeleton([[0, 0], [10, 0], [20, 5], [20, 100]], [end, end, end, end], [-1, -1, -1, -1], [[0, 1], [2, 3]]);
    expect(pickPart(short, y.mesh, 12, 1)).toMatchObject({ bone: 0, fallback: true, pivotJoint: 0, tipJoint: 1 });
    expect(pickPart(short, y.mesh, 19, 3)).toMatchObject({ bone: 1, fallback: true, pivotJoint: 3, tipJoint: 2 });
  });

  it('throws NO_SKELETON for no bones and BAD_COORDINATES for a non-finite click', () => {
    const empty = handSkeleton([[0, 0]], [end], [-1], []);
    expect(() => pickPart(empty, y.mesh, 1, 1)).toThrow(expect.objectContaining({ code: 'NO_SKELETON' }));
    for (const [px, py] of [[NaN, 1], [1, Infinity], [-Infinity, 0]]) {
      let error: unknown;
      try { pickPart(skeleton, y.mesh, px, py); } catch (e) { error = e; }
      expect(isHoneError(error) && error.code).toBe('BAD_COORDINATES');
    }
  });
});

/** The stick figure's contour CDT and a hand-made skeleton on its junction triangles. */
function stickRig(): { mesh: ClassifiedMesh; skeleton: Skeleton } {
  const mesh = meshFromPolygon(resample(stickFigure, 5));
  // Each branch joint sits on the junction triangle that one limb hangs off (found by the limb's extent).
  const hangsOff = (xLo: number, xHi: number, yLo: number, yHi: number, seed: [number, number]) => {
    const start = containing(mesh, ...seed);
    for (let t = 0; t < mesh.classes.length; t++) {
      if (mesh.classes[t] !== 2) continue;
      const part = componentOf(mesh, start, t);
      if (part.has(t)) continue;
      const inside = [...part].every((s) => { const [cx, cy] = centroid(mesh, s); return cx > xLo && cx < xHi && cy > yLo && cy < yHi; });
      if (inside) return t;
    }
    throw new Error('no junction found');
  };
  const leftShoulder = hangsOff(0, 93, 60, 90, [24, 77]);
  const rightShoulder = hangsOff(107, 200, 60, 90, [176, 77]);
  const hip = hangsOff(0, 100, 150, 240, [68, 228]);
  const joints = [[100, 28], centroid(mesh, rightShoulder), centroid(mesh, leftShoulder), centroid(mesh, hip), [24, 77], [176, 77], [68, 228], [132, 228]];
  const skeleton = handSkeleton(joints, [end, branch, branch, branch, end, end, end, end], [-1, rightShoulder, leftShoulder, hip, -1, -1, -1, -1],
    [[0, 1], [1, 2], [1, 5], [2, 4], [2, 3], [3, 6], [3, 7]]);
  return { mesh, skeleton };
}

describe('pickPart on a stick figure (contour CDT by delaunator + constrainautor)', () => {
  const { mesh, skeleton } = stickRig();
  const inBox = (t: number, x0: number, x1: number, y0: number, y1: number) => {
    const [cx, cy] = centroid(mesh, t);
    return cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1;
  };
  const limbs = {
    leftArm: (t: number) => inBox(t, 0, 88, 60, 90),
    rightArm: (t: number) => inBox(t, 112, 200, 60, 90),
    head: (t: number) => inBox(t, 80, 120, 0, 52),
    leftLeg: (t: number) => inBox(t, 0, 96, 165, 240),
    rightLeg: (t: number) => inBox(t, 104, 200, 165, 240),
  };

  it.each([
    ['leftArm', 30, 79, 4, 2],
    ['rightArm', 170, 75, 5, 1],
    ['leftLeg', 72, 215, 6, 3],
    ['rightLeg', 128, 215, 7, 3],
  ] as const)('a click near the end of %s picks it, pivots at its branch point, moves it and no other limb', (name, px, py, tip, pivot) => {
    const part = pickPart(skeleton, mesh, px, py);
    expect(part).toMatchObject({ tipJoint: tip, pivotJoint: pivot, fallback: false });
    const region = new Set(part.triangles);
    for (let t = 0; t < mesh.classes.length; t++) {
      for (const [limb, test] of Object.entries(limbs)) {
        if (!test(t)) continue;
        expect(region.has(t), `triangle ${t} of ${limb}`).toBe(limb === name);
      }
    }
  });

  it('property: the rule holds for any click (brute-force check of bone, pivot and region)', () => {
    fc.assert(
      fc.property(fc.double({ min: -20, max: 220, noNaN: true }), fc.double({ min: -20, max: 260, noNaN: true }), (px, py) => {
        const part = pickPart(skeleton, mesh, px, py);
        checkRule(skeleton, px, py, part.bone, part.fallback);
        const d = (j: number) => Math.hypot(skeleton.joints[2 * j] - px, skeleton.joints[2 * j + 1] - py);
        expect(d(part.pivotJoint)).toBeGreaterThanOrEqual(d(part.tipJoint));
        const pivotTriangle = skeleton.jointTriangles[part.pivotJoint] >= 0 ? skeleton.jointTriangles[part.pivotJoint]
          : locateTriangle(mesh.vertices, mesh.triangles, skeleton.joints[2 * part.pivotJoint], skeleton.joints[2 * part.pivotJoint + 1]);
        const tipTriangle = skeleton.jointTriangles[part.tipJoint] >= 0 ? skeleton.jointTriangles[part.tipJoint]
          : locateTriangle(mesh.vertices, mesh.triangles, skeleton.joints[2 * part.tipJoint], skeleton.joints[2 * part.tipJoint + 1]);
        expect([...part.triangles].sort((a, b) => a - b)).toEqual([...componentOf(mesh, tipTriangle, pivotTriangle)].sort((a, b) => a - b));
        for (let i = 1; i < part.triangles.length; i++) expect(part.triangles[i]).toBeGreaterThan(part.triangles[i - 1]);
      }),
      { numRuns: 300 },
    );
  });
});

/** Checks the chosen bone against a brute-force reading of the paper's rule. */
function checkRule(skeleton: Skeleton, px: number, py: number, bone: number, fallback: boolean): void {
  const J = skeleton.joints;
  const rows = [];
  for (let k = 0; k < skeleton.bones.length / 2; k++) {
    const [ax, ay, bx, by] = [J[2 * skeleton.bones[2 * k]], J[2 * skeleton.bones[2 * k] + 1], J[2 * skeleton.bones[2 * k + 1]], J[2 * skeleton.bones[2 * k + 1] + 1]];
    const candidate = (px - ax) * (bx - ax) + (py - ay) * (by - ay) >= 0 && (px - bx) * (ax - bx) + (py - by) * (ay - by) >= 0;
    const perpendicular = Math.abs((bx - ax) * (py - ay) - (by - ay) * (px - ax)) / Math.hypot(bx - ax, by - ay);
    const s = Math.max(0, Math.min(1, ((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / ((bx - ax) ** 2 + (by - ay) ** 2)));
    rows.push({ candidate, perpendicular, segment: Math.hypot(ax + s * (bx - ax) - px, ay + s * (by - ay) - py) });
  }
  const anyCandidate = rows.some((r) => r.candidate);
  expect(fallback).toBe(!anyCandidate);
  if (anyCandidate) {
    expect(rows[bone].candidate).toBe(true);
    for (const r of rows) if (r.candidate) expect(rows[bone].perpendicular).toBeLessThanOrEqual(r.perpendicular + 1e-9);
  } else {
    for (const r of rows) expect(rows[bone].segment).toBeLessThanOrEqual(r.segment + 1e-9);
  }
}

describe('locateTriangle', () => {
  it('finds the triangle holding a point, and the nearest one for a point outside', () => {
    for (let t = 0; t < y.mesh.triangles.length / 3; t++) {
      const [cx, cy] = centroid(y.mesh, t);
      expect(locateTriangle(y.mesh.vertices, y.mesh.triangles, cx, cy)).toBe(t);
    }
    const [fx, fy] = at(0, legLength + 5);
    expect(legTriangles(0).slice(4)).toContain(locateTriangle(y.mesh.vertices, y.mesh.triangles, fx, fy));
    expect(locateTriangle(new Float64Array(0), new Uint32Array(0), 0, 0)).toBe(-1);
  });
});
