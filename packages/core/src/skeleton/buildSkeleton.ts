import type { ChordalAxis, ClassifiedMesh, Skeleton, TriMesh } from '../types.ts';
import { JointKind } from '../types.ts';
import { HoneError } from '../errors.ts';
import { traceBranches, type Branch } from './traceBranches.ts';
import { pruneBranches, type PruneMesh } from './pruneBranches.ts';
import { dualSubtreeAreas } from './dualSubtreeAreas.ts';
import { findLimbTip, type FloodScratch, type LimbTip } from './findLimbTip.ts';
import { findBends, type BendSettings } from './findBends.ts';
import { findLimbRoot } from './findLimbRoot.ts';
import { blobSkeleton } from './blobSkeleton.ts';
import { placeEndJoint } from './placeEndJoint.ts';
import { placeBranchJoint } from './placeBranchJoint.ts';
import { chordOfVertex } from './chordOfVertex.ts';
import { outlineSegments } from '../math/outlineSegments.ts';
import { splitBonesLeavingShape } from './splitBonesLeavingShape.ts';

/** Options of skeleton building; every field is optional and falls back to `defaultSkeletonOptions`. */
export interface SkeletonOptions {
  /**
   * Significance pruning, reach test: a terminal branch (end → nearest branch point B) is pruned when all its
   * axis points and its limb tip lie within `minBranchRatio` × R of B, R being the radius of B's junction disc
   * (its junction triangle's circumcircle; half the shape's local width at B where there is none, e.g. without a
   * mesh), unless the protrusion test keeps it. Larger prunes more. 0 turns the test off. Default 1.5: a twig must reach
   * half a local radius beyond the body's disc at its branch point to count as a part.
   */
  readonly minBranchRatio?: number;
  /**
   * Significance pruning, protrusion test (with a mesh): a terminal branch that the reach test would prune is
   * kept when its limb tip or an axis point sticks out of the disc of B's junction triangle (its circumcircle, of
   * radius r) by at least `minProtrusion` × r: a short limb on a wide body (`pruneBranches`). Default 0.35;
   * Infinity turns it off (the reach test alone).
   */
  readonly minProtrusion?: number;
  /**
   * Significance pruning, area test: a terminal branch is pruned when the part of the shape beyond its branch
   * point's triangle holds less than this fraction of the shape's area. 0 turns the test off. Default 0.01.
   */
  readonly minAreaRatio?: number;
  /**
   * Put each end joint on its limb's tip (the terminal region's contour vertex farthest along the limb's
   * direction) instead of at the centre of the limb's end cap (`placeEndJoint`). Default false: the cap's centre
   * is where a hand or foot turns, it lies nearer the drawings' annotated hands and feet, and unlike the tip (or
   * the axis end, where Teddy's absorption happened to stop) it does not depend on how the outline is sampled.
   */
  readonly extendEnds?: boolean;
  /**
   * Add bend joints (kind `bend`) where a bone's axis bends strongly (elbows and knees become posable), and a
   * limb-root joint (kind `bend`) where each limb leaves the body (`findLimbRoot`: a shoulder, a hip, a neck),
   * so that a limb turns there rather than about its branch point deep in the chest, and a bend wherever a
   * straight bone would run outside the outline (`splitBonesLeavingShape`). Default true; false gives the paper's
   * bones between ends and branch points only.
   */
  readonly bendJoints?: boolean;
  /** Smallest turn of the smoothed axis, in degrees, for a bend joint. Default 40. */
  readonly bendAngle?: number;
  /** Smallest distance of a bend point from its bone's chord, in local widths. Default 0.5. */
  readonly bendDeviation?: number;
  /** Smallest distance along the axis from a bend joint to either joint of its bone, in local widths. Default 1. */
  readonly bendSeparation?: number;
  /** Most bend joints on one bone. Default 2. */
  readonly maxBendsPerBone?: number;
}

/** The defaults of `SkeletonOptions`. */
export const defaultSkeletonOptions: Required<SkeletonOptions> = {
  minProtrusion: 0.35,
  minBranchRatio: 1.5,
  minAreaRatio: 0.01,
  extendEnds: false,
  bendJoints: true,
  bendAngle: 40,
  bendDeviation: 0.5,
  bendSeparation: 1,
  maxBendsPerBone: 2,
};

/**
 * Builds the skeleton from the chordal axis, as the paper says: the axis's end points (degree 1) and branch
 * points (degree >= 3) are the joints, and each run of the axis between two of them becomes one straight bone.
 *
 * Beyond the paper: terminal branches that are not significant are pruned first, iteratively from the leaves
 * (`pruneBranches`: the area, reach and protrusion tests of `SkeletonOptions`; then the corners of a flat end and
 * of the body's own outline), a branch point left with two branches then joins them into one; bones whose axis
 * bends strongly are split by bend joints (`bendJoints`, `findBends`), and
 * a limb (a branch from a branch point to an end) whose branch point lies deep in the body gets a limb-root joint
 * (kind bend) where it leaves the branch point's disc (`findLimbRoot`), so that the paper's pick on the limb turns
 * it there: its pivot is the farther end of the limb's bone, now the root, not the branch point in the chest.
 * A bone whose straight chord would run outside the outline is split where its axis lies farthest from it
 * (`splitBonesLeavingShape`), so every bone lies inside the picture's shape.
 * The result is connected, and acyclic when the axis is (a polygon without holes). With holes the axis has a
 * cycle round each hole and so has the skeleton (a loop of bones; `pickPart` cuts it where it is thinnest): an
 * axis ring with nothing attached gets bend joints to break it into three bones, and two branches joining the
 * same two branch points (both sides of a hole) get at least one bend joint each, so that no bone joins the same
 * two joints as another. An axis of one vertex (a blob) gets one bone along the shape's
 * principal axis (`blobSkeleton`); only the axis's largest connected component is used.
 *
 * Where joints sit, so that they move with the picture (translated, turned, scaled, resampled) rather than with
 * the sampling of its outline: a branch joint at its junction triangle's circumcentre, moved into the triangle
 * when outside (`placeBranchJoint`: a point of the medial axis, where the centroid would follow whichever contour
 * vertex closes the triangle); an end joint at the centre of its limb's end cap (`placeEndJoint`: the largest disc
 * at the limb's far end; a disc head's centre, a hand's centre), or on the limb's tip with `extendEnds`; a bend
 * joint (elbow or limb root) on its axis vertex. Where the triangulation splits one branch point of the medial axis in two (four
 * nearly cocircular outline points: two arms leaving a torso at the same height), the two circumcentres nearly
 * coincide and the bone between them is very short; it is kept, so that each limb still has its own junction
 * triangle, the hinge the paper's pick region needs.
 *
 * Output (`Skeleton`): joints in image pixels; `jointTriangles` holds a triangle containing each joint (a branch
 * joint's junction triangle, a bend joint's axis triangle, an end joint's cap triangle); `bonePaths` lists the
 * axis vertices each bone follows (an end joint may lie off its path's last vertex, a branch joint off its first).
 *
 * @param axis Teddy's chordal axis after semicircle pruning (image pixels).
 * @param mesh The contour CDT the axis was built on (for limb tips and areas; may have no triangles).
 * @param options Pruning, tip and bend settings.
 * @throws HoneError `NO_SKELETON` when the axis is empty; `BAD_ARGUMENT` when its arrays disagree in length.
 * @example const skeleton = buildSkeleton(extractChordalAxis(mesh), mesh)
 */
export function buildSkeleton(axis: ChordalAxis, mesh: ClassifiedMesh, options: SkeletonOptions = {}): Skeleton {
  validate(axis);
  const settings = withDefaults(options);
  const traced = traceBranches(axis);
  if (traced.branches.length === 0) return blobSkeleton(axis, mesh, traced.seed);
  const meshInfo = meshInfoOf(mesh);
  const degree = pruneBranches(axis, traced, settings, meshInfo);
  const branches = traced.branches.filter((branch) => branch.alive && usable(branch));
  if (branches.length === 0) return blobSkeleton(axis, mesh, traced.seed);
  return assemble(axis, branches, degree, settings, meshInfo);
}

function validate(axis: ChordalAxis): void {
  const count = axis.vertices.length >> 1;
  if (count === 0) throw new HoneError('NO_SKELETON', 'the chordal axis is empty: the shape has no skeleton');
  if (axis.vertices.length % 2 !== 0 || axis.edges.length % 2 !== 0 || axis.vertexTriangles.length !== count || axis.vertexWidths.length !== count) {
    throw new HoneError('BAD_ARGUMENT', 'chordal axis arrays disagree in length');
  }
}

function withDefaults(options: SkeletonOptions): Required<SkeletonOptions> {
  const merged: Record<string, unknown> = { ...defaultSkeletonOptions };
  for (const [key, value] of Object.entries(options)) if (value !== undefined) merged[key] = value;
  return merged as unknown as Required<SkeletonOptions>;
}

function meshInfoOf(mesh: ClassifiedMesh): PruneMesh | null {
  const triangleCount = mesh.triangles.length / 3;
  if (triangleCount === 0) return null;
  const scratch: FloodScratch = { stamp: new Int32Array(triangleCount), stack: new Int32Array(triangleCount), mark: 0 };
  let segments: Float64Array | undefined;
  return { mesh, areas: dualSubtreeAreas(mesh), scratch, outline: () => (segments ??= outlineSegments(mesh)) };
}

/** A loop needs two interior path points to become three bones between distinct joints. */
function usable(branch: Branch): boolean {
  const { path } = branch;
  return path[0] !== path[path.length - 1] || path.length >= 4;
}

/** Growing output of `assemble`. */
interface Draft {
  readonly joints: number[];
  readonly kinds: number[];
  readonly triangles: number[];
  readonly bones: number[];
  readonly paths: number[];
  readonly starts: number[];
  readonly nodeJoint: Map<number, number>;
  /** Node placements computed before their joint was made (`placedNode`), by axis vertex. */
  readonly placed: Map<number, NodePlacement>;
}

/** Turns the surviving branches into joints and bones. */
function assemble(
  axis: ChordalAxis,
  branches: readonly Branch[],
  degree: Int32Array,
  settings: Required<SkeletonOptions>,
  meshInfo: PruneMesh | null,
): Skeleton {
  const draft: Draft = { joints: [], kinds: [], triangles: [], bones: [], paths: [], starts: [0], nodeJoint: new Map(), placed: new Map() };
  const bendSettings: BendSettings = settings.bendJoints ? settings : { ...settings, maxBendsPerBone: 0 };
  const pairs = new Map<string, number>();
  const pairOf = (path: readonly number[]) => `${Math.min(path[0], path[path.length - 1])},${Math.max(path[0], path[path.length - 1])}`;
  for (const branch of branches) pairs.set(pairOf(branch.path), (pairs.get(pairOf(branch.path)) ?? 0) + 1);
  const context: NodeContext = { axis, degree, settings, meshInfo };
  for (const branch of branches) {
    const { path } = branch;
    const splits = splitsOf(axis, path, bendSettings, (pairs.get(pairOf(path)) ?? 0) > 1);
    if (settings.bendJoints && meshInfo) addLimbRoot(axis, meshInfo.mesh, path, degree, splits, settings.bendSeparation);
    if (settings.bendJoints && meshInfo) {
      const first = placedNode(draft, context, path, 0);
      const last = placedNode(draft, context, path, path.length - 1);
      splitBonesLeavingShape(axis, path, splits, first, last, meshInfo.outline());
    }
    let from = nodeJointOf(draft, context, path, 0);
    let previous = 0;
    for (const split of [...splits, path.length - 1]) {
      const to =
        split === path.length - 1
          ? nodeJointOf(draft, context, path, split)
          : addJoint(draft, axis.vertices[2 * path[split]], axis.vertices[2 * path[split] + 1], JointKind.bend, axis.vertexTriangles[path[split]]);
      draft.bones.push(from, to);
      for (let i = previous; i <= split; i++) draft.paths.push(path[i]);
      draft.starts.push(draft.paths.length);
      from = to;
      previous = split;
    }
  }
  return {
    joints: Float64Array.from(draft.joints),
    jointKinds: Uint8Array.from(draft.kinds),
    jointTriangles: Int32Array.from(draft.triangles),
    bones: Uint32Array.from(draft.bones),
    bonePaths: Uint32Array.from(draft.paths),
    bonePathStarts: Uint32Array.from(draft.starts),
  };
}

/**
 * Bend splits of a branch; a loop always gets two, at thirds of its length when bends give fewer. A branch
 * parallel to another (two branches joining the same two nodes: both sides of a hole) gets at least one, at
 * its middle, so that the two sides are distinct bones that follow the shape rather than one chord across the hole.
 */
function splitsOf(axis: ChordalAxis, path: readonly number[], settings: BendSettings, parallel: boolean): number[] {
  const loop = path[0] === path[path.length - 1];
  const splits = findBends(axis, path, loop ? { ...settings, maxBendsPerBone: Math.max(2, settings.maxBendsPerBone) } : parallel ? { ...settings, maxBendsPerBone: Math.max(1, settings.maxBendsPerBone) } : settings);
  if (parallel && !loop && splits.length === 0 && path.length >= 3) return [path.length >> 1];
  if (!loop || splits.length >= 2) return splits;
  const last = path.length - 1;
  return [Math.max(1, Math.round(last / 3)), Math.min(last - 1, Math.max(2, Math.round((2 * last) / 3)))];
}

/**
 * Adds the limb-root split (`findLimbRoot`) to `splits` (ascending indices into `path`) when the branch is a limb:
 * one node a branch point, the other an end.
 */
function addLimbRoot(axis: ChordalAxis, mesh: TriMesh, path: readonly number[], degree: Int32Array, splits: number[], separation: number): void {
  const last = path.length - 1;
  const fromStart = degree[path[0]] >= 3 && degree[path[last]] === 1;
  if (!fromStart && !(degree[path[last]] >= 3 && degree[path[0]] === 1)) return;
  const limb = fromStart ? path : path.slice().reverse();
  const next = fromStart ? (splits.length > 0 ? splits[0] : last) : splits.length > 0 ? last - splits[splits.length - 1] : last;
  const root = findLimbRoot(axis, mesh, limb, next, separation);
  if (root < 0) return;
  if (fromStart) splits.unshift(root);
  else splits.push(last - root);
}

/** What placing a node's joint needs. */
interface NodeContext {
  readonly axis: ChordalAxis;
  readonly degree: Int32Array;
  readonly settings: Required<SkeletonOptions>;
  readonly meshInfo: PruneMesh | null;
}

/** The joint of the node at `path[index]` (created on first use), placed as `buildSkeleton` says. */
function nodeJointOf(draft: Draft, context: NodeContext, path: readonly number[], index: number): number {
  const known = draft.nodeJoint.get(path[index]);
  if (known !== undefined) return known;
  const { x, y, kind, triangle } = placementOf(draft, context, path, index);
  const joint = addJoint(draft, x, y, kind, triangle);
  draft.nodeJoint.set(path[index], joint);
  return joint;
}

/** Where the node at `path[index]` has its joint (already made, or as `nodeJointOf` will make it), image pixels. */
function placedNode(draft: Draft, context: NodeContext, path: readonly number[], index: number): [number, number] {
  const known = draft.nodeJoint.get(path[index]);
  if (known !== undefined) return [draft.joints[2 * known], draft.joints[2 * known + 1]];
  const { x, y } = placementOf(draft, context, path, index);
  return [x, y];
}

/** `nodePlacement`, computed once per node. */
function placementOf(draft: Draft, context: NodeContext, path: readonly number[], index: number): NodePlacement {
  const cached = draft.placed.get(path[index]);
  if (cached) return cached;
  const placement = nodePlacement(context, path, index);
  draft.placed.set(path[index], placement);
  return placement;
}

/** A node's joint: position (image pixels), kind and a triangle holding it. */
interface NodePlacement {
  readonly x: number;
  readonly y: number;
  readonly kind: JointKind;
  readonly triangle: number;
}

/** The joint of the node at `path[index]` (see `buildSkeleton`). */
function nodePlacement({ axis, degree, settings, meshInfo }: NodeContext, path: readonly number[], index: number): NodePlacement {
  const vertex = path[index];
  const nodeDegree = degree[vertex];
  let x = axis.vertices[2 * vertex];
  let y = axis.vertices[2 * vertex + 1];
  let triangle = axis.vertexTriangles[vertex];
  let kind: JointKind = nodeDegree >= 3 ? JointKind.branch : nodeDegree === 1 ? JointKind.end : JointKind.bend;
  if (kind === JointKind.branch && meshInfo && triangle >= 0 && chordOfVertex(axis, meshInfo.mesh, vertex) === null) {
    [x, y] = placeBranchJoint(meshInfo.mesh, triangle);
  }
  if (kind === JointKind.end && meshInfo) {
    const towardEnd = index === 0 ? path.slice().reverse() : path;
    const tip: LimbTip | null = findLimbTip(axis, meshInfo.mesh, towardEnd, meshInfo.scratch);
    if (tip && settings.extendEnds) {
      x = tip.x;
      y = tip.y;
      triangle = tip.triangle;
    } else if (tip) {
      const cap = placeEndJoint(axis, meshInfo.mesh, towardEnd, tip, meshInfo.scratch, meshInfo.outline(), degree[towardEnd[0]] === 1);
      x = cap.x;
      y = cap.y;
      triangle = cap.triangle;
    }
  }
  return { x, y, kind, triangle };
}

function addJoint(draft: Draft, x: number, y: number, kind: JointKind, triangle: number): number {
  draft.joints.push(x, y);
  draft.kinds.push(kind);
  draft.triangles.push(triangle);
  return draft.kinds.length - 1;
}
