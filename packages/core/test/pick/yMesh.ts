// A hand-made Y-shaped mesh: a central triangle (id 0) with a strip of 3 quads (6 triangles) on each edge.
// Leg k holds triangles 1 + 6k .. 6 + 6k. Its adjacency is a tree, as the contour CDT's is.
import type { ClassifiedMesh, Skeleton } from '../../src/types.ts';
import { classify } from './meshHelpers.ts';

export const legLength = 30;
const rungs = 3;

/** The Y mesh, plus each leg's edge midpoint and outward unit normal. */
export function yMesh(): { mesh: ClassifiedMesh; midpoints: [number, number][]; normals: [number, number][]; centre: [number, number] } {
  const corners: [number, number][] = [[-10, 0], [10, 0], [0, 17.320508075688775]];
  const centre: [number, number] = [0, 17.320508075688775 / 3];
  const vertices: number[] = corners.flat();
  const triangles: number[] = [0, 1, 2];
  const midpoints: [number, number][] = [];
  const normals: [number, number][] = [];
  for (let k = 0; k < 3; k++) {
    const a = k;
    const b = (k + 1) % 3;
    const [ax, ay] = corners[a];
    const [bx, by] = corners[b];
    const mx = (ax + bx) / 2;
    const my = (ay + by) / 2;
    const length = Math.hypot(mx - centre[0], my - centre[1]);
    const n: [number, number] = [(mx - centre[0]) / length, (my - centre[1]) / length];
    midpoints.push([mx, my]);
    normals.push(n);
    let p = a;
    let q = b;
    for (let r = 1; r <= rungs; r++) {
      const d = (legLength * r) / rungs;
      const p2 = vertices.length / 2;
      vertices.push(ax + n[0] * d, ay + n[1] * d);
      const q2 = vertices.length / 2;
      vertices.push(bx + n[0] * d, by + n[1] * d);
      triangles.push(p, q, q2, p, q2, p2);
      p = p2;
      q = q2;
    }
  }
  return { mesh: classify(new Float64Array(vertices), new Uint32Array(triangles)), midpoints, normals, centre };
}

/** A skeleton from joint positions, kinds, triangles (-1 = unknown) and bones; bone paths left empty. */
export function handSkeleton(joints: number[][], kinds: number[], triangles: number[], bones: number[][]): Skeleton {
  return {
    joints: new Float64Array(joints.flat()),
    jointKinds: new Uint8Array(kinds),
    jointTriangles: new Int32Array(triangles),
    bones: new Uint32Array(bones.flat()),
    bonePaths: new Uint32Array(0),
    bonePathStarts: new Uint32Array(bones.length + 1),
  };
}

/** Ids of leg k's triangles. */
export function legTriangles(k: number): number[] {
  return Array.from({ length: 2 * rungs }, (_, i) => 1 + 2 * rungs * k + i);
}
