import type { ChordalAxis, ClassifiedMesh, Skeleton } from '../types.ts';
import { HoneError } from '../errors.ts';

/** What one piece brings to a merge: its contour CDT, its chordal axis and its skeleton (image pixels). */
export interface MergeablePiece {
  readonly mesh: ClassifiedMesh;
  readonly axis: ChordalAxis;
  readonly skeleton: Skeleton;
  /** Loop cuts `[a0, b0, ...]`, the piece's own mesh vertex ids (`RigPiece.loopCuts`); absent: none. */
  readonly loopCuts?: Uint32Array;
}

/**
 * Several pieces laid into one mesh, one axis and one skeleton: piece p's ids are its own shifted by its start.
 * No triangle neighbours another piece's (the pieces' meshes stay apart), so the paper's pick and region flood,
 * which walk the adjacency, never leave the piece they start in.
 */
export interface MergedPieces {
  /** The pieces' contour CDTs, vertices and triangles concatenated piece after piece. */
  readonly mesh: ClassifiedMesh;
  /** The pieces' chordal axes concatenated (vertex ids and triangle ids shifted). */
  readonly axis: ChordalAxis;
  /** The pieces' skeletons concatenated (joint, triangle and axis ids shifted). */
  readonly skeleton: Skeleton;
  /** The pieces' loop cuts, mesh vertex ids of the merged mesh. */
  readonly loopCuts: Uint32Array;
  /** Per merged triangle, the piece it belongs to. */
  readonly trianglePiece: Uint32Array;
  /** Per merged joint, the piece it belongs to. */
  readonly jointPiece: Uint32Array;
  /** `pieceCount + 1` offsets: piece p's vertices are `vertexStarts[p] .. vertexStarts[p + 1])`. */
  readonly vertexStarts: Uint32Array;
  /** `pieceCount + 1` offsets of each piece's triangles. */
  readonly triangleStarts: Uint32Array;
  /** `pieceCount + 1` offsets of each piece's joints. */
  readonly jointStarts: Uint32Array;
  /** `pieceCount + 1` offsets of each piece's bones (bone pairs). */
  readonly boneStarts: Uint32Array;
}

/**
 * Merges pieces (`Rig.pieces`, main piece first) into one mesh, axis and skeleton, keeping which piece each
 * triangle and joint came from; piece 0's ids are unchanged, so a one-piece merge equals that piece.
 * @param pieces The pieces, each with its own ids (image pixels, origin top-left, y down).
 * @returns The merged arrays and each piece's id ranges.
 * @throws HoneError `BAD_ARGUMENT` when there is no piece.
 * @example const merged = mergePieces(rig.pieces); merged.trianglePiece[t] // the piece of triangle t
 */
export function mergePieces(pieces: readonly MergeablePiece[]): MergedPieces {
  if (pieces.length === 0) throw new HoneError('BAD_ARGUMENT', 'there is no piece to merge');
  const starts = (count: (p: MergeablePiece) => number) => {
    const out = new Uint32Array(pieces.length + 1);
    pieces.forEach((p, i) => (out[i + 1] = out[i] + count(p)));
    return out;
  };
  const vertexStarts = starts((p) => p.mesh.vertices.length >> 1);
  const triangleStarts = starts((p) => p.mesh.triangles.length / 3);
  const jointStarts = starts((p) => p.skeleton.joints.length >> 1);
  const boneStarts = starts((p) => p.skeleton.bones.length >> 1);
  const axisStarts = starts((p) => p.axis.vertices.length >> 1);
  const pathStarts = starts((p) => p.skeleton.bonePaths.length);
  const at = (i: number) => ({ v: vertexStarts[i], t: triangleStarts[i], j: jointStarts[i], a: axisStarts[i], path: pathStarts[i] });
  const mesh: ClassifiedMesh = {
    vertices: concat(Float64Array, pieces.map((p) => p.mesh.vertices)),
    triangles: concat(Uint32Array, pieces.map((p, i) => shifted(p.mesh.triangles, at(i).v))),
    neighbors: concat(Int32Array, pieces.map((p, i) => shifted(p.mesh.neighbors, at(i).t))),
    classes: concat(Uint8Array, pieces.map((p) => p.mesh.classes)),
  };
  const axis: ChordalAxis = {
    vertices: concat(Float64Array, pieces.map((p) => p.axis.vertices)),
    edges: concat(Uint32Array, pieces.map((p, i) => shifted(p.axis.edges, at(i).a))),
    vertexTriangles: concat(Int32Array, pieces.map((p, i) => shifted(p.axis.vertexTriangles, at(i).t))),
    vertexWidths: concat(Float64Array, pieces.map((p) => p.axis.vertexWidths)),
  };
  const pathStartsMerged = new Uint32Array(boneStarts[pieces.length] + 1);
  pieces.forEach((p, i) => pathStartsMerged.set(shifted(p.skeleton.bonePathStarts.subarray(0, p.skeleton.bones.length >> 1), at(i).path), boneStarts[i]));
  pathStartsMerged[boneStarts[pieces.length]] = pathStarts[pieces.length];
  const skeleton: Skeleton = {
    joints: concat(Float64Array, pieces.map((p) => p.skeleton.joints)),
    jointKinds: concat(Uint8Array, pieces.map((p) => p.skeleton.jointKinds)),
    jointTriangles: concat(Int32Array, pieces.map((p, i) => shifted(p.skeleton.jointTriangles, at(i).t))),
    bones: concat(Uint32Array, pieces.map((p, i) => shifted(p.skeleton.bones, at(i).j))),
    bonePaths: concat(Uint32Array, pieces.map((p, i) => shifted(p.skeleton.bonePaths, at(i).a))),
    bonePathStarts: pathStartsMerged,
  };
  const loopCuts = concat(Uint32Array, pieces.map((p, i) => shifted(p.loopCuts ?? new Uint32Array(0), at(i).v)));
  return {
    mesh, axis, skeleton, loopCuts,
    trianglePiece: ranges(triangleStarts), jointPiece: ranges(jointStarts),
    vertexStarts, triangleStarts, jointStarts, boneStarts,
  };
}

type Typed = Float64Array | Uint32Array | Int32Array | Uint8Array;

/** The arrays one after another, in a new array of the same kind. */
function concat<T extends Typed>(Kind: { new (length: number): T }, parts: readonly T[]): T {
  const out = new Kind(parts.reduce((sum, p) => sum + p.length, 0));
  let o = 0;
  for (const p of parts) {
    (out as Typed).set(p as never, o);
    o += p.length;
  }
  return out;
}

/** A copy of an id array with every id shifted by `offset`; `-1` (none) stays `-1`. */
function shifted<T extends Uint32Array | Int32Array>(ids: T, offset: number): T {
  const out = ids.slice() as T;
  if (offset === 0) return out;
  for (let i = 0; i < out.length; i++) if (out[i] >= 0) out[i] += offset;
  return out;
}

/** Per item, the range it falls in: `starts` are `count + 1` ascending offsets. */
function ranges(starts: Uint32Array): Uint32Array {
  const out = new Uint32Array(starts[starts.length - 1]);
  for (let p = 0; p + 1 < starts.length; p++) out.fill(p, starts[p], starts[p + 1]);
  return out;
}
