import { HoneError } from '../errors.ts';
import { JointKind, type ClassifiedMesh, type Skeleton } from '../types.ts';
import { triangleClassNames } from './rigJson.ts';
import { locateTriangle } from '../pick/locateTriangle.ts';

/** The parts of a `hone-rig` file that pick and pose work on, as typed arrays. */
export interface LoadedRig {
  /** Picture width in pixels. */
  readonly width: number;
  /** Picture height in pixels. */
  readonly height: number;
  /** The contour CDT with classes and neighbours rebuilt from its triangles. */
  readonly mesh: ClassifiedMesh;
  /** The skeleton (bone paths empty when the file has none). */
  readonly skeleton: Skeleton;
  /** Loop cuts for picking, `[a0, b0, ...]` triangulation vertex ids (empty when the file has none). */
  readonly loopCuts: Uint32Array;
  /** The main piece's cuts (`cuts`), each `[x0, y0, ...]` image pixels; empty when the file has none. */
  readonly cuts: readonly Float64Array[];
  /** Every piece, the top level first (`pieces[0]` holds the same mesh, skeleton and cuts as above). */
  readonly pieces: readonly { readonly mesh: ClassifiedMesh; readonly skeleton: Skeleton; readonly loopCuts: Uint32Array }[];
}

/**
 * Reads a parsed `hone-rig` v1 object (see `RigJson`) back into typed arrays, checking it as it goes.
 * @param value The result of `JSON.parse` on a rig file.
 * @param name The file's name, for messages.
 * @throws HoneError `NOT_A_RIG` when the value is not a well-formed hone-rig v1 object.
 */
export function rigFromJson(value: unknown, name = 'rig'): LoadedRig {
  const fail = (why: string): never => {
    throw new HoneError('NOT_A_RIG', `${name} is not a hone rig: ${why}`);
  };
  if (!isObject(value) || value.format !== 'hone-rig') fail('missing "format": "hone-rig"');
  const rig = value as Record<string, unknown>;
  if (rig.version !== 1) fail(`unsupported version ${JSON.stringify(rig.version)} (expected 1)`);
  const width = positiveInteger(rig.width) ?? fail('"width" must be a positive integer');
  const height = positiveInteger(rig.height) ?? fail('"height" must be a positive integer');
  const main = readPiece(rig, '', fail);
  const extra = rig.pieces === undefined ? [] : Array.isArray(rig.pieces) ? rig.pieces : fail('"pieces" must be a list');
  const pieces = [main, ...extra.map((piece: unknown, i: number) => (isObject(piece) ? readPiece(piece, `pieces[${i}].`, fail) : fail(`"pieces[${i}]" must be an object`)))];
  const cutList = rig.cuts === undefined ? [] : Array.isArray(rig.cuts) ? rig.cuts : fail('"cuts" must be [[[x, y], ...], ...]');
  const cuts = cutList.map((cut: unknown, c: number) => readPoints(cut) ?? fail(`"cuts[${c}]" must be [[x, y], ...]`));
  return { width, height, mesh: main.mesh, skeleton: main.skeleton, loopCuts: main.loopCuts, cuts, pieces };
}

/** Reads one piece's triangulation, skeleton and loop cuts (the top level, or an entry of `pieces`). */
function readPiece(rig: Record<string, unknown>, where: string, fail: (why: string) => never) {
  const triangulation = isObject(rig.triangulation) ? rig.triangulation : fail(`missing "${where}triangulation"`);
  const skeletonValue = isObject(rig.skeleton) ? rig.skeleton : fail(`missing "${where}skeleton"`);

  const vertices = readPoints(triangulation.vertices) ?? fail(`"${where}triangulation.vertices" must be [[x, y], ...]`);
  const vertexCount = vertices.length / 2;
  const triangles = readIds(triangulation.triangles, 3, vertexCount) ?? fail(`"${where}triangulation.triangles" must be [[a, b, c], ...] of vertex ids`);
  const classes = readClasses(triangulation.classes, triangles.length / 3) ?? fail(`"${where}triangulation.classes" must name one class per triangle`);
  const neighbors = linkTriangles(triangles, vertexCount);

  const jointList = Array.isArray(skeletonValue.joints) ? skeletonValue.joints : fail(`"${where}skeleton.joints" must be a list`);
  const joints = new Float64Array(jointList.length * 2);
  const jointKinds = new Uint8Array(jointList.length);
  const jointTriangles = new Int32Array(jointList.length);
  jointList.forEach((joint: unknown, j: number) => {
    if (!isObject(joint) || !Number.isFinite(joint.x) || !Number.isFinite(joint.y)) fail(`${where}joint ${j} needs finite "x" and "y"`);
    const entry = joint as Record<string, unknown>;
    const kind = JointKind[entry.kind as keyof typeof JointKind];
    if (kind === undefined) fail(`${where}joint ${j} has unknown kind ${JSON.stringify(entry.kind)}`);
    joints[2 * j] = entry.x as number;
    joints[2 * j + 1] = entry.y as number;
    jointKinds[j] = kind;
    const triangle = entry.triangle;
    jointTriangles[j] = Number.isInteger(triangle) && (triangle as number) >= -1 && (triangle as number) < triangles.length / 3
      ? (triangle as number)
      : locateTriangle(vertices, triangles, joints[2 * j], joints[2 * j + 1]);
  });
  const bones = readIds(skeletonValue.bones, 2, jointList.length) ?? fail(`"${where}skeleton.bones" must be [[i, j], ...] of joint ids`);
  const { bonePaths, bonePathStarts } = readPaths(skeletonValue.paths, bones.length / 2) ?? fail(`"${where}skeleton.paths" must hold one list of axis vertex ids per bone`);
  const loopCuts = rig.loopCuts === undefined ? new Uint32Array(0) : (readIds(rig.loopCuts, 2, vertexCount) ?? fail(`"${where}loopCuts" must be [[a, b], ...] of vertex ids`));
  const mesh: ClassifiedMesh = { vertices, triangles, neighbors, classes };
  const skeleton: Skeleton = { joints, jointKinds, jointTriangles, bones, bonePaths, bonePathStarts };
  return { mesh, skeleton, loopCuts };
}

/** Reads the optional per-bone axis paths; absent paths give every bone an empty one. */
function readPaths(value: unknown, boneCount: number): { bonePaths: Uint32Array; bonePathStarts: Uint32Array } | undefined {
  const bonePathStarts = new Uint32Array(boneCount + 1);
  if (value === undefined) return { bonePaths: new Uint32Array(0), bonePathStarts };
  if (!Array.isArray(value) || value.length !== boneCount) return undefined;
  const ids: number[] = [];
  for (let b = 0; b < boneCount; b++) {
    const path = value[b];
    if (!Array.isArray(path) || !path.every((id) => Number.isInteger(id) && id >= 0)) return undefined;
    ids.push(...(path as number[]));
    bonePathStarts[b + 1] = ids.length;
  }
  return { bonePaths: Uint32Array.from(ids), bonePathStarts };
}

function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function positiveInteger(value: unknown): number | undefined {
  return Number.isInteger(value) && (value as number) > 0 ? (value as number) : undefined;
}

function readPoints(value: unknown): Float64Array | undefined {
  if (!Array.isArray(value)) return undefined;
  const out = new Float64Array(value.length * 2);
  for (let i = 0; i < value.length; i++) {
    const p = value[i];
    if (!Array.isArray(p) || p.length !== 2 || !Number.isFinite(p[0]) || !Number.isFinite(p[1])) return undefined;
    out[2 * i] = p[0];
    out[2 * i + 1] = p[1];
  }
  return out;
}

function readIds(value: unknown, size: number, limit: number): Uint32Array | undefined {
  if (!Array.isArray(value)) return undefined;
  const out = new Uint32Array(value.length * size);
  for (let i = 0; i < value.length; i++) {
    const tuple = value[i];
    if (!Array.isArray(tuple) || tuple.length !== size) return undefined;
    for (let k = 0; k < size; k++) {
      const id = tuple[k];
      if (!Number.isInteger(id) || id < 0 || id >= limit) return undefined;
      out[i * size + k] = id;
    }
  }
  return out;
}

function readClasses(value: unknown, count: number): Uint8Array | undefined {
  if (!Array.isArray(value) || value.length !== count) return undefined;
  const out = new Uint8Array(count);
  for (let i = 0; i < count; i++) {
    const c = (triangleClassNames as readonly unknown[]).indexOf(value[i]);
    if (c < 0) return undefined;
    out[i] = c;
  }
  return out;
}

/** Rebuilds `neighbors` (the TriMesh layout, -1 on boundary edges) by matching each edge with its reverse. */
function linkTriangles(triangles: Uint32Array, vertexCount: number): Int32Array {
  const neighbors = new Int32Array(triangles.length).fill(-1);
  const open = new Map<number, number>();
  for (let e = 0; e < triangles.length; e++) {
    const a = triangles[e];
    const b = triangles[e - (e % 3) + ((e % 3) + 1) % 3];
    const twin = open.get(b * vertexCount + a);
    if (twin !== undefined) {
      neighbors[e] = Math.floor(twin / 3);
      neighbors[twin] = Math.floor(e / 3);
      open.delete(b * vertexCount + a);
    } else {
      open.set(a * vertexCount + b, e);
    }
  }
  return neighbors;
}
