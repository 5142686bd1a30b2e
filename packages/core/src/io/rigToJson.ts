import type { Rig, RigPiece } from '../pipeline/buildRig.ts';
import { jointKindNames } from '../types.ts';
import { triangleClassNames, type RigJson, type RigPieceJson } from './rigJson.ts';

/**
 * Turns a rig into the plain `hone-rig` v1 JSON object (see `RigJson`), coordinates rounded to 1/1000 px.
 * @example JSON.stringify(rigToJson(buildRig(picture)))
 */
export function rigToJson(rig: Rig): RigJson {
  const main = pieceToJson(rig);
  const json: RigJson = {
    format: 'hone-rig',
    version: 1,
    width: rig.width,
    height: rig.height,
    source: rig.source,
    contour: main.contour,
    holes: main.holes,
    triangulation: main.triangulation,
    axis: main.axis,
    skeleton: main.skeleton,
    loopCuts: main.loopCuts,
  };
  if (rig.cuts?.length) json.cuts = rig.cuts.map(toPoints);
  if (rig.contacts?.length) json.contacts = rig.contacts.map((c) => [round(c[0]), round(c[1]), round(c[2]), round(c[3])]);
  const others = (rig.pieces ?? []).slice(1);
  if (others.length > 0) json.pieces = others.map(pieceToJson);
  if (rig.attachments?.length) {
    json.attachments = rig.attachments.map((a) => ({ piece: a.piece, target: a.target, bone: a.bone, anchor: [round(a.x), round(a.y)] }));
  }
  return json;
}

/** One piece (or the rig's top level) in the hone-rig layout. */
function pieceToJson(piece: Omit<RigPiece, 'area' | 'loopCuts'> & { readonly loopCuts?: Uint32Array }): RigPieceJson {
  const { mesh, axis, skeleton } = piece;
  const jointCount = skeleton.jointKinds.length;
  const joints: RigJson['skeleton']['joints'] = [];
  for (let j = 0; j < jointCount; j++) {
    joints.push({
      x: round(skeleton.joints[2 * j]),
      y: round(skeleton.joints[2 * j + 1]),
      kind: jointKindNames[skeleton.jointKinds[j]],
      triangle: skeleton.jointTriangles[j],
    });
  }
  const paths: number[][] = [];
  for (let b = 0; b + 1 < skeleton.bonePathStarts.length; b++) {
    paths.push(Array.from(skeleton.bonePaths.subarray(skeleton.bonePathStarts[b], skeleton.bonePathStarts[b + 1])));
  }
  return {
    contour: toPoints(piece.polygon.points),
    holes: piece.holes.map((hole) => toPoints(hole.points)),
    triangulation: {
      vertices: toPoints(mesh.vertices),
      triangles: toTuples(mesh.triangles, 3) as [number, number, number][],
      classes: Array.from(mesh.classes, (c) => triangleClassNames[c]),
    },
    axis: { vertices: toPoints(axis.vertices), edges: toTuples(axis.edges, 2) as [number, number][] },
    skeleton: { joints, bones: toTuples(skeleton.bones, 2) as [number, number][], paths },
    loopCuts: toTuples(piece.loopCuts ?? new Uint32Array(0), 2) as [number, number][],
  };
}

function round(value: number): number {
  return Math.round(value * 1000) / 1000;
}

function toPoints(flat: Float64Array): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([round(flat[i]), round(flat[i + 1])]);
  return out;
}

function toTuples(flat: ArrayLike<number>, size: number): number[][] {
  const out: number[][] = [];
  for (let i = 0; i + size <= flat.length; i += size) out.push(Array.from({ length: size }, (_, k) => flat[i + k]));
  return out;
}
