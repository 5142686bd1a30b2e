import type { ChordalAxis, Skeleton, TriMesh } from '../types.ts';
import { JointKind, jointKindNames } from '../types.ts';

/** What `checkSkeleton` may also check. */
export interface CheckSkeletonOptions {
  /** The axis the skeleton was built on: bone paths must then be walks on it, and inner joints lie on their path's vertex. */
  readonly axis?: ChordalAxis;
  /** Accept cycles (a shape with holes). Default false: the skeleton must be a tree. */
  readonly allowCycles?: boolean;
  /** The mesh the skeleton was built on: every joint with a triangle (`jointTriangles` >= 0) must then lie in it. */
  readonly mesh?: TriMesh;
}

/**
 * The invariant problems of a skeleton, one readable line each; an empty list means it is sound.
 *
 * Checked: array lengths agree; coordinates are finite; bones join two distinct existing joints; there is at least
 * one bone; joints of kind end have degree 1, branch >= 3, bend 2; the joints are connected; there is no cycle
 * (unless allowed); `bonePathStarts` is a non-decreasing cut of `bonePaths` from 0 to its length with a non-empty
 * path per bone; bones meeting at a branch or bend joint all reach it at the same axis vertex. With the axis:
 * path ids exist, consecutive path vertices are joined by an axis edge, each bend joint sits on its bones' axis
 * vertex, and each branch joint lies within its axis vertex's width of it (a branch joint is placed in its junction
 * triangle, at the circumcentre rather than the axis's centroid; end joints sit in the limb's end cap). With the
 * mesh: each joint lies in (or on the edge of) its `jointTriangles` triangle, when it names one.
 *
 * @param skeleton The skeleton to check (image pixels).
 * @param options The axis, and whether cycles are allowed.
 * @returns Problems found, empty when none.
 * @example expect(checkSkeleton(buildSkeleton(axis, mesh))).toEqual([])
 */
export function checkSkeleton(skeleton: Skeleton, options: CheckSkeletonOptions = {}): string[] {
  const problems: string[] = [];
  const jointCount = skeleton.jointKinds.length;
  const boneCount = skeleton.bones.length >> 1;
  checkLengths(skeleton, problems);
  if (problems.length > 0) return problems;
  for (let i = 0; i < skeleton.joints.length; i++) {
    if (!Number.isFinite(skeleton.joints[i])) problems.push(`joint ${i >> 1} has a non-finite coordinate`);
  }
  if (boneCount === 0) problems.push('the skeleton has no bone');
  const degree = new Int32Array(jointCount);
  for (let k = 0; k < boneCount; k++) {
    const a = skeleton.bones[2 * k];
    const b = skeleton.bones[2 * k + 1];
    if (a >= jointCount || b >= jointCount) problems.push(`bone ${k} names a joint that does not exist`);
    else if (a === b) problems.push(`bone ${k} joins joint ${a} to itself`);
    else {
      degree[a]++;
      degree[b]++;
    }
  }
  if (problems.length > 0) return problems;
  checkDegrees(skeleton, degree, problems);
  checkTopology(skeleton, options.allowCycles ?? false, problems);
  checkPaths(skeleton, options.axis, problems);
  if (options.mesh) checkTriangles(skeleton, options.mesh, problems);
  return problems;
}

function checkLengths(skeleton: Skeleton, problems: string[]): void {
  const jointCount = skeleton.jointKinds.length;
  const boneCount = skeleton.bones.length >> 1;
  if (skeleton.joints.length !== 2 * jointCount) problems.push(`joints has ${skeleton.joints.length} numbers for ${jointCount} joint kinds`);
  if (skeleton.jointTriangles.length !== jointCount) problems.push(`jointTriangles has ${skeleton.jointTriangles.length} entries for ${jointCount} joints`);
  if (skeleton.bones.length % 2 !== 0) problems.push('bones has an odd length');
  if (skeleton.bonePathStarts.length !== boneCount + 1) {
    problems.push(`bonePathStarts has ${skeleton.bonePathStarts.length} entries for ${boneCount} bones`);
    return;
  }
  const starts = skeleton.bonePathStarts;
  if (starts[0] !== 0 || starts[boneCount] !== skeleton.bonePaths.length) problems.push('bonePathStarts does not run from 0 to bonePaths.length');
  for (let k = 0; k < boneCount; k++) if (starts[k + 1] <= starts[k]) problems.push(`bone ${k} has an empty path`);
}

function checkDegrees(skeleton: Skeleton, degree: Int32Array, problems: string[]): void {
  for (let j = 0; j < degree.length; j++) {
    const kind = skeleton.jointKinds[j];
    const ok = kind === JointKind.end ? degree[j] === 1 : kind === JointKind.branch ? degree[j] >= 3 : kind === JointKind.bend ? degree[j] === 2 : false;
    if (!ok) problems.push(`joint ${j} of kind ${jointKindNames[kind] ?? kind} has degree ${degree[j]}`);
  }
}

/** Connectivity and cycles by union–find over the bones. */
function checkTopology(skeleton: Skeleton, allowCycles: boolean, problems: string[]): void {
  const jointCount = skeleton.jointKinds.length;
  const parent = Int32Array.from({ length: jointCount }, (_, i) => i);
  const find = (i: number): number => {
    while (parent[i] !== i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  let cycles = 0;
  let pieces = jointCount;
  for (let k = 0; k < skeleton.bones.length >> 1; k++) {
    const a = find(skeleton.bones[2 * k]);
    const b = find(skeleton.bones[2 * k + 1]);
    if (a === b) cycles++;
    else {
      parent[a] = b;
      pieces--;
    }
  }
  if (pieces > 1) problems.push(`the skeleton falls into ${pieces} pieces`);
  if (cycles > 0 && !allowCycles) problems.push(`the skeleton has ${cycles} cycle(s)`);
}

/** Bone paths: shared axis vertices at inner joints, and (with the axis) walks on the axis ending on inner joints. */
function checkPaths(skeleton: Skeleton, axis: ChordalAxis | undefined, problems: string[]): void {
  const { bones, bonePaths, bonePathStarts, jointKinds, joints } = skeleton;
  const atJoint = new Int32Array(jointKinds.length).fill(-1);
  const edgeSet = axis ? axisEdgeSet(axis) : null;
  const axisCount = axis ? axis.vertices.length >> 1 : 0;
  for (let k = 0; k < bones.length >> 1; k++) {
    const first = bonePaths[bonePathStarts[k]];
    const last = bonePaths[bonePathStarts[k + 1] - 1];
    for (const [joint, vertex] of [[bones[2 * k], first], [bones[2 * k + 1], last]]) {
      if (jointKinds[joint] === JointKind.end) continue;
      if (atJoint[joint] >= 0 && atJoint[joint] !== vertex) problems.push(`bones meet joint ${joint} at different axis vertices`);
      atJoint[joint] = vertex;
      if (axis && vertex < axisCount && !nearVertex(axis, vertex, joints[2 * joint], joints[2 * joint + 1], jointKinds[joint])) {
        problems.push(`joint ${joint} is not at its axis vertex ${vertex}`);
      }
    }
    if (!edgeSet) continue;
    for (let i = bonePathStarts[k]; i < bonePathStarts[k + 1]; i++) {
      if (bonePaths[i] >= axisCount) problems.push(`bone ${k} path names axis vertex ${bonePaths[i]}, which does not exist`);
      else if (i > bonePathStarts[k] && !edgeSet.has(key(bonePaths[i - 1], bonePaths[i]))) {
        problems.push(`bone ${k} path steps from ${bonePaths[i - 1]} to ${bonePaths[i]} without an axis edge`);
      }
    }
  }
}

/** A bend joint must be exactly at its axis vertex, a branch joint within the vertex's width of it. */
function nearVertex(axis: ChordalAxis, vertex: number, x: number, y: number, kind: number): boolean {
  const dx = x - axis.vertices[2 * vertex];
  const dy = y - axis.vertices[2 * vertex + 1];
  if (kind !== JointKind.branch) return dx === 0 && dy === 0;
  return Math.hypot(dx, dy) <= axis.vertexWidths[vertex];
}

/** Every joint that names a triangle lies in it: the three edge cross products agree in sign, up to rounding. */
function checkTriangles(skeleton: Skeleton, mesh: TriMesh, problems: string[]): void {
  const { vertices: v, triangles } = mesh;
  const triangleCount = triangles.length / 3;
  for (let j = 0; j < skeleton.jointTriangles.length; j++) {
    const t = skeleton.jointTriangles[j];
    if (t < 0) continue;
    if (t >= triangleCount) {
      problems.push(`joint ${j} names triangle ${t}, which does not exist`);
      continue;
    }
    const x = skeleton.joints[2 * j];
    const y = skeleton.joints[2 * j + 1];
    let positive = false;
    let negative = false;
    for (let k = 0; k < 3; k++) {
      const a = 2 * triangles[3 * t + k];
      const b = 2 * triangles[3 * t + ((k + 1) % 3)];
      const ex = v[b] - v[a];
      const ey = v[b + 1] - v[a + 1];
      const cross = ex * (y - v[a + 1]) - ey * (x - v[a]);
      // Rounding of a point computed on an edge: allow a part in 1e9 of the edge's squared length.
      const slack = 1e-9 * (ex * ex + ey * ey);
      if (cross > slack) positive = true;
      if (cross < -slack) negative = true;
    }
    if (positive && negative) problems.push(`joint ${j} is not in its triangle ${t}`);
  }
}

function axisEdgeSet(axis: ChordalAxis): Set<number> {
  const set = new Set<number>();
  for (let e = 0; e < axis.edges.length; e += 2) set.add(key(axis.edges[e], axis.edges[e + 1]));
  return set;
}

/** An unordered pair of vertex ids as one number (ids stay far below 2^26). */
function key(a: number, b: number): number {
  return a < b ? a * 67108864 + b : b * 67108864 + a;
}
