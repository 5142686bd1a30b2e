import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { placeBranchJoint } from '../../src/skeleton/placeBranchJoint.ts';
import { buildSkeleton } from '../../src/skeleton/buildSkeleton.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind, type Contour, type Skeleton, type TriMesh } from '../../src/types.ts';
import { jointsOfKind, meshAndAxis, resampledPolygon, worstMatch } from './synthetic.ts';

/** A one-triangle mesh. */
function triangle(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): TriMesh {
  return { vertices: new Float64Array([ax, ay, bx, by, cx, cy]), triangles: new Uint32Array([0, 1, 2]), neighbors: new Int32Array([-1, -1, -1]) };
}

/** Twice the signed area of (a, b, p): which side of a → b the point p lies on. */
function side(ax: number, ay: number, bx: number, by: number, px: number, py: number): number {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

describe('placeBranchJoint', () => {
  it('is the circumcentre of an acute triangle, equidistant from its corners', () => {
    const [x, y] = placeBranchJoint(triangle(0, 0, 10, 0, 4, 8), 0);
    const d = [Math.hypot(x, y), Math.hypot(x - 10, y), Math.hypot(x - 4, y - 8)];
    expect(d[1]).toBeCloseTo(d[0], 9);
    expect(d[2]).toBeCloseTo(d[0], 9);
    expect(x).toBeCloseTo(5, 9);
  });

  it('is the midpoint of a right triangle’s hypotenuse, for either diagonal of a square (the tie case)', () => {
    expect(placeBranchJoint(triangle(0, 0, 20, 0, 20, 20), 0)).toEqual([10, 10]);
    expect(placeBranchJoint(triangle(0, 0, 20, 20, 0, 20), 0)).toEqual([10, 10]);
    expect(placeBranchJoint(triangle(20, 0, 20, 20, 0, 20), 0)).toEqual([10, 10]);
  });

  it('moves the circumcentre of an obtuse triangle to the nearest point of the triangle, on its longest edge', () => {
    // Circumcentre of (0,0), (20,0), (10,2) lies at (10, -24): outside, below the long edge.
    const [x, y] = placeBranchJoint(triangle(0, 0, 20, 0, 10, 2), 0);
    expect(x).toBeCloseTo(10, 9);
    expect(y).toBeCloseTo(0, 9);
  });

  it('always lies in (or on) its triangle', () => {
    const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(coordinate, coordinate, coordinate, coordinate, coordinate, coordinate), ([ax, ay, bx, by, cx, cy]) => {
        const area = side(ax, ay, bx, by, cx, cy);
        fc.pre(Math.abs(area) > 1e-3);
        const [x, y] = placeBranchJoint(triangle(ax, ay, bx, by, cx, cy), 0);
        const slack = 1e-7 * (1 + Math.abs(area));
        const signs = [side(ax, ay, bx, by, x, y), side(bx, by, cx, cy, x, y), side(cx, cy, ax, ay, x, y)].map((s) => s * Math.sign(area));
        for (const s of signs) expect(s).toBeGreaterThanOrEqual(-slack);
      }),
      { numRuns: 500 },
    );
  });
});

describe('end joints at the centre of the end cap (placeEndJoint, through buildSkeleton)', () => {
  /** Corners of a disc of radius r about (cx, cy), about every 4 px, turning from angle a0 to a1 (y down). */
  const arc = (cx: number, cy: number, r: number, a0: number, a1: number) => {
    const n = Math.max(2, Math.round((Math.abs(a1 - a0) * r) / 4));
    return Array.from({ length: n + 1 }, (_, i) => [cx + r * Math.cos(a0 + ((a1 - a0) * i) / n), cy + r * Math.sin(a0 + ((a1 - a0) * i) / n)] as [number, number]);
  };

  it('finds a disc head’s centre whatever the rotation of its sampling', () => {
    // The same head on a neck, its outline samples turned by a fraction of their spacing each time.
    for (const turn of [0, 0.25, 0.5, 0.75]) {
      const step = 4 / 36;
      const neck = Math.asin(10 / 36);
      const head = arc(120, 60, 36, Math.PI / 2 + neck + turn * step, 2 * Math.PI + Math.PI / 2 - neck);
      const { mesh, axis } = meshAndAxis(resampledPolygon([...head, [130, 200], [110, 200]], 4));
      const skeleton = buildSkeleton(axis, mesh);
      expect(checkSkeleton(skeleton, { axis, mesh })).toEqual([]);
      expect(worstMatch([[120, 60]], jointsOfKind(skeleton, JointKind.end)), `turn ${turn}`).toBeLessThanOrEqual(2);
    }
  });

  /**
   * A body disc (60, 100) r 40 with an arm to x = 220 of half-width w, its hand round (about (220, 100)) or flat
   * (the side x = 220 + w), the outline sampled every `step` px along its length from `phase` (a fraction of a step).
   */
  const armOutline = (w: number, step: number, phase: number, hand: 'round' | 'flat'): Contour => {
    const shoulder = 60 + Math.sqrt(40 * 40 - w * w);
    const curve: [number, number][] = [[shoulder, 100 - w], [220, 100 - w]];
    if (hand === 'round') curve.push(...arc(220, 100, w, -Math.PI / 2, Math.PI / 2).slice(1, -1));
    else curve.push([220 + w, 100 - w], [220 + w, 100 + w]);
    curve.push([220, 100 + w], [shoulder, 100 + w], ...arc(60, 100, 40, Math.asin(w / 40), 2 * Math.PI - Math.asin(w / 40)).slice(1, -1));
    return { points: sampleClosed(curve, step, phase) };
  };

  // Bug: the cap score's winner among the CDT's circumcentres jumped with the outline's sampling (4.9 px on a flat
  // hand 16 px wide, 1.2 px on a round one), so a rescaled picture moved its end joints (ladyBug_walk's back 6.8 px).
  it('keeps a hand’s end joint in place, within 0.6 px, wherever the outline’s samples fall (smoothCapCentre)', () => {
    for (const hand of ['round', 'flat'] as const) {
      for (const w of [8, 12, 20]) {
        for (const step of [3, 6, 9]) {
          const found = [0, 0.2, 0.4, 0.6, 0.8].map((phase) => {
            const { mesh, axis } = meshAndAxis(armOutline(w, step, phase, hand));
            const skeleton = buildSkeleton(axis, mesh);
            expect(checkSkeleton(skeleton, { axis, mesh })).toEqual([]);
            return jointsOfKind(skeleton, JointKind.end).reduce((a, b) => (b[0] > a[0] ? b : a));
          });
          const label = `${hand} hand, half-width ${w}, samples every ${step} px`;
          const spread = Math.max(...found.flatMap(([x, y]) => found.map(([u, v]) => Math.hypot(u - x, v - y))));
          expect(spread, `${label}: spread over sampling phases`).toBeLessThanOrEqual(0.6);
          // The cap's centre (a flat end's: half a width inside it), up to the weighted mean's lean towards the tip.
          expect(worstMatch([[220, 100]], found), `${label}: off the cap's centre`).toBeLessThanOrEqual(0.06 * w + 0.2);
        }
      }
    }
  });

  it('puts extendEnds joints on the outline and default ones inside, each in the triangle it names', () => {
    const corners = arc(60, 100, 20, Math.PI / 2, (3 * Math.PI) / 2).concat(arc(220, 100, 20, -Math.PI / 2, Math.PI / 2));
    const { mesh, axis } = meshAndAxis(resampledPolygon(corners, 4));
    const inside = buildSkeleton(axis, mesh);
    const tips = buildSkeleton(axis, mesh, { extendEnds: true });
    expect(checkSkeleton(inside, { axis, mesh })).toEqual([]);
    expect(checkSkeleton(tips, { axis, mesh })).toEqual([]);
    expect(worstMatch([[60, 100], [220, 100]], jointsOfKind(inside, JointKind.end))).toBeLessThanOrEqual(1);
    // A tip is an outline vertex of the cap: 20 px from its centre.
    for (const [x, y] of jointsOfKind(tips, JointKind.end)) expect(Math.abs(Math.hypot(x - (x < 140 ? 60 : 220), y - 100) - 20)).toBeLessThan(0.5);
  });
});

/** `count` points evenly spaced by arc length (about `step` px) along the closed polyline, from `phase` of a spacing on. */
function sampleClosed(corners: readonly (readonly [number, number])[], step: number, phase: number): Float64Array {
  const lengths = [0];
  corners.forEach(([x, y], i) => {
    const [u, v] = corners[(i + 1) % corners.length];
    lengths.push(lengths[i] + Math.hypot(u - x, v - y));
  });
  const total = lengths[corners.length];
  const count = Math.round(total / step);
  const out = new Float64Array(2 * count);
  let i = 0;
  for (let k = 0; k < count; k++) {
    const s = ((k + phase) * total) / count;
    while (lengths[i + 1] < s) i++;
    const [x, y] = corners[i];
    const [u, v] = corners[(i + 1) % corners.length];
    const f = (s - lengths[i]) / (lengths[i + 1] - lengths[i]);
    out[2 * k] = x + f * (u - x);
    out[2 * k + 1] = y + f * (v - y);
  }
  return out;
}

describe('checkSkeleton placement rules', () => {
  /** A star: branch joint 0 at (0, 0) on axis vertex 0, three ends; the axis is the three arms. */
  const axis = {
    vertices: new Float64Array([0, 0, 10, 0, 20, 0, -10, 0, -20, 0, 0, 10, 0, 20]),
    edges: new Uint32Array([0, 1, 1, 2, 0, 3, 3, 4, 0, 5, 5, 6]),
    vertexTriangles: new Int32Array(7).fill(-1),
    vertexWidths: new Float64Array(7).fill(8),
  };
  const star = (bx: number, by: number, triangles = new Int32Array(4).fill(-1)): Skeleton => ({
    joints: new Float64Array([bx, by, 20, 0, -20, 0, 0, 20]),
    jointKinds: new Uint8Array([JointKind.branch, JointKind.end, JointKind.end, JointKind.end]),
    jointTriangles: triangles,
    bones: new Uint32Array([0, 1, 0, 2, 0, 3]),
    bonePaths: new Uint32Array([0, 1, 2, 0, 3, 4, 0, 5, 6]),
    bonePathStarts: new Uint32Array([0, 3, 6, 9]),
  });

  it('accepts a branch joint within its axis vertex’s width of it, not farther', () => {
    expect(checkSkeleton(star(3, 4), { axis })).toEqual([]);
    expect(checkSkeleton(star(6, 6), { axis })).toEqual(['joint 0 is not at its axis vertex 0', 'joint 0 is not at its axis vertex 0', 'joint 0 is not at its axis vertex 0']);
  });

  it('wants a bend joint exactly on its axis vertex', () => {
    const bent: Skeleton = {
      joints: new Float64Array([-20, 0, 0.5, 0, 20, 0]),
      jointKinds: new Uint8Array([JointKind.end, JointKind.bend, JointKind.end]),
      jointTriangles: new Int32Array(3).fill(-1),
      bones: new Uint32Array([0, 1, 1, 2]),
      bonePaths: new Uint32Array([4, 3, 0, 0, 1, 2]),
      bonePathStarts: new Uint32Array([0, 3, 6]),
    };
    expect(checkSkeleton(bent, { axis })).toEqual(['joint 1 is not at its axis vertex 0', 'joint 1 is not at its axis vertex 0']);
  });

  it('with the mesh, wants every joint in the triangle it names', () => {
    const mesh = triangle(-60, -30, 60, -30, 0, 60);
    expect(checkSkeleton(star(0, 0, new Int32Array([0, 0, 0, 0])), { axis, mesh })).toEqual([]);
    const outside = star(0, 0, new Int32Array([0, 0, 0, 0]));
    (outside.joints as Float64Array)[7] = 65;
    expect(checkSkeleton(outside, { mesh })).toEqual(['joint 3 is not in its triangle 0']);
    expect(checkSkeleton(star(0, 0, new Int32Array([0, 5, -1, -1])), { mesh })).toEqual(['joint 1 names triangle 5, which does not exist']);
  });
});
