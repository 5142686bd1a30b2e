// Test-only builders: hand-made chordal axes (polylines with widths) and polygon meshes.
import type { ChordalAxis, ClassifiedMesh, Contour, Skeleton } from '../../src/types.ts';
import { JointKind } from '../../src/types.ts';
import { triangulatePolygon } from '../../src/triangulate/triangulatePolygon.ts';
import { classifyTriangles } from '../../src/triangulate/classifyTriangles.ts';
import { extractChordalAxis } from '../../src/axis/extractChordalAxis.ts';

/** A polyline of the axis: points [x, y] and one width for all of them (or one per point). */
export interface AxisLine {
  readonly points: readonly (readonly [number, number])[];
  readonly width: number | readonly number[];
}

/** Builds a ChordalAxis from polylines; points with equal coordinates become one vertex. No mesh triangles. */
export function axisFromLines(lines: readonly AxisLine[]): ChordalAxis {
  const ids = new Map<string, number>();
  const xy: number[] = [];
  const widths: number[] = [];
  const edges: number[] = [];
  for (const line of lines) {
    let previous = -1;
    line.points.forEach(([x, y], i) => {
      const key = `${x},${y}`;
      let id = ids.get(key);
      const width = typeof line.width === 'number' ? line.width : line.width[i];
      if (id === undefined) {
        id = widths.length;
        ids.set(key, id);
        xy.push(x, y);
        widths.push(width);
      } else widths[id] = Math.max(widths[id], width);
      if (previous >= 0 && previous !== id) edges.push(previous, id);
      previous = id;
    });
  }
  return {
    vertices: Float64Array.from(xy),
    edges: Uint32Array.from(edges),
    vertexTriangles: new Int32Array(widths.length).fill(-1),
    vertexWidths: Float64Array.from(widths),
  };
}

/** Points from (x0, y0) to (x1, y1) every `step` pixels, both ends included. */
export function segment(x0: number, y0: number, x1: number, y1: number, step = 2): [number, number][] {
  const n = Math.max(1, Math.round(Math.hypot(x1 - x0, y1 - y0) / step));
  return Array.from({ length: n + 1 }, (_, i) => [x0 + ((x1 - x0) * i) / n, y0 + ((y1 - y0) * i) / n] as [number, number]);
}

/** A mesh with no triangles: pruning and tips then work on the axis alone. */
export const emptyMesh: ClassifiedMesh = {
  vertices: new Float64Array(0),
  triangles: new Uint32Array(0),
  neighbors: new Int32Array(0),
  classes: new Uint8Array(0),
};

/** A closed polygon through `corners`, each edge resampled every about `spacing` pixels (Teddy wants even sampling). */
export function resampledPolygon(corners: readonly (readonly [number, number])[], spacing = 4): Contour {
  const out: number[] = [];
  corners.forEach(([x0, y0], i) => {
    const [x1, y1] = corners[(i + 1) % corners.length];
    const n = Math.max(1, Math.round(Math.hypot(x1 - x0, y1 - y0) / spacing));
    for (let k = 0; k < n; k++) out.push(x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n);
  });
  return { points: Float64Array.from(out) };
}

/** Polygon → CDT → classes → Teddy's pruned axis. */
export function meshAndAxis(polygon: Contour): { mesh: ClassifiedMesh; axis: ChordalAxis } {
  const mesh = classifyTriangles(triangulatePolygon(polygon));
  return { mesh, axis: extractChordalAxis(mesh) };
}

/** Maps every corner through f. */
export function mapCorners(corners: readonly (readonly [number, number])[], f: (x: number, y: number) => [number, number]) {
  return corners.map(([x, y]) => f(x, y));
}

/** Count of joints of a kind. */
export function countKind(skeleton: Skeleton, kind: JointKind): number {
  return skeleton.jointKinds.reduce((n, k) => n + (k === kind ? 1 : 0), 0);
}

/** Joint positions of a kind as [x, y] pairs. */
export function jointsOfKind(skeleton: Skeleton, kind: JointKind): [number, number][] {
  const out: [number, number][] = [];
  skeleton.jointKinds.forEach((k, i) => {
    if (k === kind) out.push([skeleton.joints[2 * i], skeleton.joints[2 * i + 1]]);
  });
  return out;
}

/** The largest distance from a point of `a` to its nearest point of `b` (a one-sided Hausdorff distance). */
export function worstMatch(a: readonly (readonly [number, number])[], b: readonly (readonly [number, number])[]): number {
  let worst = 0;
  for (const [x, y] of a) worst = Math.max(worst, Math.min(...b.map(([u, v]) => Math.hypot(u - x, v - y))));
  return worst;
}

/** Bone k's path as an array of axis vertex ids. */
export function bonePath(skeleton: Skeleton, k: number): number[] {
  return Array.from(skeleton.bonePaths.subarray(skeleton.bonePathStarts[k], skeleton.bonePathStarts[k + 1]));
}
