import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildSkeleton } from '../../src/skeleton/buildSkeleton.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind, type ChordalAxis } from '../../src/types.ts';
import { isHoneError } from '../../src/errors.ts';
import { axisFromLines, bonePath, countKind, emptyMesh, jointsOfKind, segment } from './synthetic.ts';

const noBends = { bendJoints: false } as const;

/** Three arms of length 100 from (200, 200), width 20. */
function star(extra: { points: [number, number][]; width: number }[] = []): ChordalAxis {
  return axisFromLines([
    { points: segment(200, 200, 300, 200), width: 20 },
    { points: segment(200, 200, 100, 200), width: 20 },
    { points: segment(200, 200, 200, 100), width: 20 },
    ...extra,
  ]);
}

describe('buildSkeleton on hand-made axes', () => {
  it('joins a star into three bones from its branch point to its three ends', () => {
    const axis = star();
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(countKind(skeleton, JointKind.branch)).toBe(1);
    expect(jointsOfKind(skeleton, JointKind.branch)).toEqual([[200, 200]]);
    expect(jointsOfKind(skeleton, JointKind.end).sort()).toEqual([[100, 200], [200, 100], [300, 200]].sort());
    expect(skeleton.bones.length / 2).toBe(3);
    // Each bone follows its arm's 51 axis vertices.
    for (let k = 0; k < 3; k++) expect(bonePath(skeleton, k)).toHaveLength(51);
  });

  it('makes one bone of a single sausage, end to end', () => {
    const axis = axisFromLines([{ points: segment(10, 50, 210, 50), width: 30 }]);
    const skeleton = buildSkeleton(axis, emptyMesh);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(Array.from(skeleton.jointKinds)).toEqual([JointKind.end, JointKind.end]);
    expect(Array.from(skeleton.joints)).toEqual([10, 50, 210, 50]);
    expect(Array.from(skeleton.bones)).toEqual([0, 1]);
  });

  it('prunes a short twig at the branch point and keeps the three limbs', () => {
    // Local radius at the centre is 10: a twig reaching 8 px stays inside 1.5 radii.
    const axis = star([{ points: segment(200, 200, 200, 208), width: 6 }]);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(countKind(skeleton, JointKind.end)).toBe(3);
    expect(countKind(skeleton, JointKind.branch)).toBe(1);
    const raw = buildSkeleton(axis, emptyMesh, { ...noBends, minBranchRatio: 0, minAreaRatio: 0 });
    expect(countKind(raw, JointKind.end)).toBe(4);
  });

  it('prunes a twig off the middle of a limb and merges the limb back into one bone', () => {
    const axis = star([{ points: segment(250, 200, 250, 206), width: 4 }]);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(skeleton.bones.length / 2).toBe(3);
    expect(jointsOfKind(skeleton, JointKind.branch)).toEqual([[200, 200]]);
    const arm = [0, 1, 2].map((k) => bonePath(skeleton, k)).find((p) => p.length === 51 && axis.vertices[2 * p[50]] === 300);
    expect(arm).toBeDefined();
  });

  it('keeps a real limb even when it is narrow', () => {
    const axis = star([{ points: segment(200, 200, 200, 260), width: 8 }]);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(countKind(skeleton, JointKind.end)).toBe(4);
  });

  it('of two short twigs forking at a limb tip keeps one, so the limb keeps its end', () => {
    const fork = [
      { points: segment(300, 200, 305, 195, 1), width: 20 },
      { points: segment(300, 200, 304, 206, 1), width: 20 },
    ];
    const axis = star(fork);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(countKind(skeleton, JointKind.end)).toBe(3);
    expect(countKind(skeleton, JointKind.branch)).toBe(1);
    const [farthest] = jointsOfKind(skeleton, JointKind.end).sort((a, b) => b[0] - a[0]);
    expect(farthest[0]).toBeGreaterThan(300);
  });

  it('prunes iteratively: a twig with its own twigs goes once they are gone', () => {
    // A small tree of twigs near the centre: a 6 px twig forking into two 3 px twigs.
    const axis = star([
      { points: segment(200, 200, 200, 206, 1), width: 8 },
      { points: segment(200, 206, 203, 209, 1), width: 6 },
      { points: segment(200, 206, 197, 209, 1), width: 6 },
    ]);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(countKind(skeleton, JointKind.end)).toBe(3);
    expect(countKind(skeleton, JointKind.branch)).toBe(1);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
  });

  it('adds a bend joint at the corner of an L-shaped limb and none on a straight one', () => {
    const l = axisFromLines([{ points: [...segment(0, 0, 100, 0), ...segment(100, 0, 100, 100).slice(1)], width: 16 }]);
    const bent = buildSkeleton(l, emptyMesh);
    expect(checkSkeleton(bent, { axis: l })).toEqual([]);
    expect(countKind(bent, JointKind.bend)).toBe(1);
    const [corner] = jointsOfKind(bent, JointKind.bend);
    expect(Math.hypot(corner[0] - 100, corner[1])).toBeLessThanOrEqual(4);
    expect(countKind(buildSkeleton(l, emptyMesh, noBends), JointKind.bend)).toBe(0);
    // A straight limb with pixel noise of ±1 px gets no bend.
    const wobbly = segment(0, 0, 200, 0).map(([x, y], i) => [x, y + (i % 3) - 1] as [number, number]);
    expect(countKind(buildSkeleton(axisFromLines([{ points: wobbly, width: 16 }]), emptyMesh), JointKind.bend)).toBe(0);
    // A gentle 20° kink is below the 40° threshold.
    const kink = [...segment(0, 0, 100, 0), ...segment(100, 0, 100 + 94, 34.2).slice(1)];
    expect(countKind(buildSkeleton(axisFromLines([{ points: kink, width: 16 }]), emptyMesh), JointKind.bend)).toBe(0);
  });

  it('splits a zig-zag limb at most maxBendsPerBone times, never within a local width of a joint', () => {
    const zig = [...segment(0, 0, 60, 0), ...segment(60, 0, 60, 60).slice(1), ...segment(60, 60, 120, 60).slice(1), ...segment(120, 60, 120, 120).slice(1)];
    const axis = axisFromLines([{ points: zig, width: 12 }]);
    const skeleton = buildSkeleton(axis, emptyMesh);
    expect(countKind(skeleton, JointKind.bend)).toBe(2);
    expect(countKind(buildSkeleton(axis, emptyMesh, { maxBendsPerBone: 3 }), JointKind.bend)).toBe(3);
    // A corner 8 px from an end (width 12) is too close to it: whatever bend is found lies >= 12 px along the axis from both ends.
    const near = axisFromLines([{ points: [...segment(0, 0, 8, 0), ...segment(8, 0, 8, 100).slice(1)], width: 12 }]);
    for (const [x, y] of jointsOfKind(buildSkeleton(near, emptyMesh), JointKind.bend)) {
      expect(x + y).toBeGreaterThanOrEqual(12);
      expect(100 - y).toBeGreaterThanOrEqual(12);
    }
  });

  it('breaks an axis ring (around a hole) into three bones with bend joints', () => {
    const ring = [...segment(0, 0, 100, 0), ...segment(100, 0, 100, 100).slice(1), ...segment(100, 100, 0, 100).slice(1), ...segment(0, 100, 0, 0).slice(1)];
    const axis = axisFromLines([{ points: ring, width: 10 }]);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(checkSkeleton(skeleton, { axis, allowCycles: true })).toEqual([]);
    expect(checkSkeleton(skeleton, { axis })).toEqual(['the skeleton has 1 cycle(s)']);
    expect(skeleton.bones.length / 2).toBe(3);
  });

  it('keeps only the largest component of a broken axis', () => {
    const axis = axisFromLines([
      { points: segment(0, 0, 100, 0), width: 10 },
      { points: segment(0, 50, 10, 50), width: 10 },
    ]);
    const skeleton = buildSkeleton(axis, emptyMesh, noBends);
    expect(Array.from(skeleton.joints)).toEqual([0, 0, 100, 0]);
  });

  it('gives a one-vertex axis (a blob) one bone along the principal axis', () => {
    const corners: number[] = [];
    for (let i = 0; i < 32; i++) corners.push(100 + 60 * Math.cos((i * Math.PI) / 16), 80 + 20 * Math.sin((i * Math.PI) / 16));
    const triangles: number[] = [];
    for (let i = 1; i < 31; i++) triangles.push(0, i, i + 1);
    const mesh = { vertices: Float64Array.from(corners), triangles: Uint32Array.from(triangles), neighbors: new Int32Array(triangles.length).fill(-1), classes: new Uint8Array(30) };
    const axis: ChordalAxis = { vertices: new Float64Array([100, 80]), edges: new Uint32Array(0), vertexTriangles: new Int32Array([3]), vertexWidths: new Float64Array([40]) };
    const skeleton = buildSkeleton(axis, mesh);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(Array.from(skeleton.jointKinds)).toEqual([JointKind.end, JointKind.end]);
    const [x0, y0, x1, y1] = skeleton.joints;
    expect(Math.abs(y0 - 80)).toBeLessThan(1e-6);
    expect(Math.abs(y1 - 80)).toBeLessThan(1e-6);
    expect(Math.abs(x1 - x0)).toBeCloseTo(90, 6);
    expect(Array.from(skeleton.jointTriangles).every((t) => t >= 0)).toBe(true);
  });

  it('throws NO_SKELETON on an empty axis', () => {
    const empty: ChordalAxis = { vertices: new Float64Array(0), edges: new Uint32Array(0), vertexTriangles: new Int32Array(0), vertexWidths: new Float64Array(0) };
    let caught: unknown;
    try {
      buildSkeleton(empty, emptyMesh);
    } catch (error) {
      caught = error;
    }
    expect(isHoneError(caught) && caught.code).toBe('NO_SKELETON');
  });
});

/** A random tree of straight polylines: node i > 0 hangs off a random earlier node (vertex ids, not coordinates, join them). */
const randomTree = fc
  .record({
    parents: fc.array(fc.nat(), { minLength: 1, maxLength: 14 }),
    angles: fc.array(fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), { minLength: 14, maxLength: 14 }),
    lengths: fc.array(fc.double({ min: 3, max: 120, noNaN: true }), { minLength: 14, maxLength: 14 }),
    widths: fc.array(fc.double({ min: 2, max: 60, noNaN: true }), { minLength: 14, maxLength: 14 }),
    bend: fc.boolean(),
  })
  .map(({ parents, angles, lengths, widths, bend }) => {
    const xy = [500, 500];
    const w = [widths[0]];
    const edges: number[] = [];
    const nodes = [0];
    parents.forEach((p, i) => {
      const from = nodes[p % nodes.length];
      const [x0, y0] = [xy[2 * from], xy[2 * from + 1]];
      const points = segment(x0, y0, x0 + lengths[i] * Math.cos(angles[i]), y0 + lengths[i] * Math.sin(angles[i]), 3);
      let previous = from;
      for (const [x, y] of points.slice(1)) {
        xy.push(x, y);
        w.push(widths[i]);
        edges.push(previous, w.length - 1);
        previous = w.length - 1;
      }
      nodes.push(previous);
    });
    const axis: ChordalAxis = {
      vertices: Float64Array.from(xy),
      edges: Uint32Array.from(edges),
      vertexTriangles: new Int32Array(w.length).fill(-1),
      vertexWidths: Float64Array.from(w),
    };
    return { axis, bend };
  });

describe('buildSkeleton invariants on random trees', () => {
  it('is connected, acyclic, with consistent kinds and paths (checkSkeleton)', () => {
    fc.assert(
      fc.property(randomTree, ({ axis, bend }) => {
        const skeleton = buildSkeleton(axis, emptyMesh, { bendJoints: bend });
        expect(checkSkeleton(skeleton, { axis })).toEqual([]);
      }),
      { numRuns: 300 },
    );
  });

  it('without pruning keeps exactly the axis ends and branch points', () => {
    fc.assert(
      fc.property(randomTree, ({ axis }) => {
        const skeleton = buildSkeleton(axis, emptyMesh, { minBranchRatio: 0, minAreaRatio: 0, bendJoints: false });
        const degree = new Int32Array(axis.vertexWidths.length);
        for (const v of axis.edges) degree[v]++;
        expect(countKind(skeleton, JointKind.end)).toBe(degree.filter((d) => d === 1).length);
        expect(countKind(skeleton, JointKind.branch)).toBe(degree.filter((d) => d >= 3).length);
      }),
      { numRuns: 200 },
    );
  });

  it('pruning only removes ends, never adds them, and never leaves fewer than two', () => {
    fc.assert(
      fc.property(randomTree, ({ axis }) => {
        const raw = buildSkeleton(axis, emptyMesh, { minBranchRatio: 0, minAreaRatio: 0, bendJoints: false });
        const pruned = buildSkeleton(axis, emptyMesh, { bendJoints: false });
        const ends = countKind(pruned, JointKind.end);
        expect(ends).toBeLessThanOrEqual(countKind(raw, JointKind.end));
        expect(ends).toBeGreaterThanOrEqual(2);
      }),
      { numRuns: 200 },
    );
  });
});
