import { describe, expect, it } from 'vitest';
import { buildSkeleton } from '../../src/skeleton/buildSkeleton.ts';
import { checkSkeleton } from '../../src/check/checkSkeleton.ts';
import { JointKind } from '../../src/types.ts';
import { countKind, jointsOfKind, mapCorners, meshAndAxis, resampledPolygon, worstMatch } from './synthetic.ts';

type Corners = readonly (readonly [number, number])[];

const bar: Corners = [[20, 90], [220, 90], [220, 110], [20, 110]];
const lBar: Corners = [[20, 20], [160, 20], [160, 180], [140, 180], [140, 40], [20, 40]];
/** A 40 px wide bar with a 6 px triangular bump on its top side. */
const bumpyBar: Corners = [[20, 80], [110, 80], [116, 74], [122, 80], [220, 80], [220, 120], [20, 120]];
/** A 40 px wide bar with a 20 px wide, 80 px long arm up from its middle. */
const armedBar: Corners = [[20, 80], [110, 80], [110, 0], [130, 0], [130, 80], [220, 80], [220, 120], [20, 120]];
/** A stick figure: head, arms, legs around a 40 px torso. */
const figure: Corners = [
  [130, 20], [170, 20], [170, 70], [260, 70], [260, 90], [170, 90], [170, 170], [200, 260], [180, 266], [150, 190],
  [120, 266], [100, 260], [130, 170], [130, 90], [40, 90], [40, 70], [130, 70],
];

/** Corners on a circle arc from angle a0 to a1 (radians, y down), every about 4 px. */
function arc(cx: number, cy: number, r: number, a0: number, a1: number): [number, number][] {
  const n = Math.max(2, Math.round((Math.abs(a1 - a0) * r) / 4));
  return Array.from({ length: n + 1 }, (_, i) => {
    const a = a0 + ((a1 - a0) * i) / n;
    return [cx + r * Math.cos(a), cy + r * Math.sin(a)] as [number, number];
  });
}

function skeletonOf(corners: Corners, options = {}) {
  const { mesh, axis } = meshAndAxis(resampledPolygon(corners, 4));
  const skeleton = buildSkeleton(axis, mesh, options);
  return { mesh, axis, skeleton };
}

describe('buildSkeleton on polygons (real CDT and axis)', () => {
  it('a straight bar is one bone from tip to tip, no bend', () => {
    const { axis, mesh, skeleton } = skeletonOf(bar, { extendEnds: true });
    expect(checkSkeleton(skeleton, { axis, mesh })).toEqual([]);
    expect(countKind(skeleton, JointKind.end)).toBe(2);
    expect(countKind(skeleton, JointKind.branch)).toBe(0);
    expect(countKind(skeleton, JointKind.bend)).toBe(0);
    // With extendEnds the ends move out to the bar's short sides (x = 20 and 220).
    const xs = jointsOfKind(skeleton, JointKind.end).map(([x]) => x).sort((a, b) => a - b);
    expect(xs[0]).toBeLessThanOrEqual(21);
    expect(xs[1]).toBeGreaterThanOrEqual(219);
    // By default an end joint is its cap's centre: half the bar's width (20 px) inside each flat end, on its centre line.
    const inner = skeletonOf(bar).skeleton;
    expect(worstMatch([[30, 100], [210, 100]], jointsOfKind(inner, JointKind.end))).toBeLessThanOrEqual(1);
  });

  it('puts an end joint at the centre of a round cap, whatever the spur Teddy leaves on its rim', () => {
    // A capsule arm (radius 20) and a disc head (radius 36) on a 20 px wide neck, sampled every 4 px.
    const capsule = arc(60, 100, 20, Math.PI / 2, (3 * Math.PI) / 2).concat(arc(220, 100, 20, -Math.PI / 2, Math.PI / 2));
    const arm = skeletonOf(capsule);
    expect(checkSkeleton(arm.skeleton, { axis: arm.axis, mesh: arm.mesh })).toEqual([]);
    expect(worstMatch([[60, 100], [220, 100]], jointsOfKind(arm.skeleton, JointKind.end))).toBeLessThanOrEqual(1.5);
    const neck = Math.asin(10 / 36);
    const head = arc(120, 60, 36, Math.PI / 2 + neck, 2 * Math.PI + Math.PI / 2 - neck);
    const headed = skeletonOf([...head, [130, 200], [110, 200]]);
    expect(checkSkeleton(headed.skeleton, { axis: headed.axis, mesh: headed.mesh })).toEqual([]);
    const ends = jointsOfKind(headed.skeleton, JointKind.end);
    expect(ends).toHaveLength(2);
    expect(worstMatch([[120, 60]], ends)).toBeLessThanOrEqual(2);
  });

  it('an L-shaped bar gets one bend joint near its corner', () => {
    const { axis, skeleton } = skeletonOf(lBar);
    expect(checkSkeleton(skeleton, { axis })).toEqual([]);
    expect(countKind(skeleton, JointKind.end)).toBe(2);
    const bends = jointsOfKind(skeleton, JointKind.bend);
    expect(bends).toHaveLength(1);
    expect(Math.hypot(bends[0][0] - 150, bends[0][1] - 30)).toBeLessThan(15);
    expect(countKind(skeletonOf(lBar, { bendJoints: false }).skeleton, JointKind.bend)).toBe(0);
  });

  it('prunes a small bump but keeps a real arm', () => {
    const bumpy = skeletonOf(bumpyBar).skeleton;
    expect(countKind(bumpy, JointKind.end)).toBe(2);
    const armed = skeletonOf(armedBar);
    expect(checkSkeleton(armed.skeleton, { axis: armed.axis })).toEqual([]);
    expect(countKind(armed.skeleton, JointKind.end)).toBe(3);
    const ends = jointsOfKind(armed.skeleton, JointKind.end);
    expect(worstMatch([[120, 0]], ends)).toBeLessThan(12);
  });

  it('a stick figure has one end per limb and head, and a tree skeleton', () => {
    const { axis, mesh, skeleton } = skeletonOf(figure);
    expect(checkSkeleton(skeleton, { axis, mesh })).toEqual([]);
    const ends = jointsOfKind(skeleton, JointKind.end);
    expect(ends).toHaveLength(5);
    // Head and arms end in the centre of their end caps: half their width (40 and 20 px) inside their flat ends.
    expect(worstMatch([[150, 40], [50, 80], [250, 80]], ends)).toBeLessThanOrEqual(2);
    // The legs' ends are slanted against the legs: their joints lie within 15 px of the outline's tips.
    expect(worstMatch([[150, 40], [50, 80], [250, 80], [110, 263], [190, 263]], ends)).toBeLessThan(15);
    for (let j = 0; j < skeleton.jointKinds.length; j++) expect(skeleton.jointTriangles[j]).toBeLessThan(mesh.triangles.length / 3);
  });

  const transforms: [string, (x: number, y: number) => [number, number], number][] = [
    ['translated', (x, y) => [x + 37, y + 11], 1],
    ['rotated by 90°', (x, y) => [300 - y, x], 1],
    ['scaled ×2', (x, y) => [2 * x, 2 * y], 2],
  ];
  for (const [name, f, scale] of transforms) {
    it(`moves with the shape when ${name}`, () => {
      const before = skeletonOf(figure).skeleton;
      // Sampling stays 4 px per edge point, scaled with the shape, so the two CDTs match.
      const { mesh, axis } = meshAndAxis(resampledPolygon(mapCorners(figure, f), 4 * scale));
      const after = buildSkeleton(axis, mesh);
      expect(checkSkeleton(after, { axis })).toEqual([]);
      for (const kind of [JointKind.end, JointKind.branch]) {
        expect(countKind(after, kind)).toBe(countKind(before, kind));
        const mapped = jointsOfKind(before, kind).map(([x, y]) => f(x, y));
        expect(worstMatch(mapped, jointsOfKind(after, kind))).toBeLessThanOrEqual(2 * scale);
      }
    });
  }
});
