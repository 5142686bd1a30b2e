import {
  dragLimbEnd,
  encodePng,
  dragWithPins,
  pickPart,
  posePicture,
  precomputeJointedSkin,
  prepareDeformation,
  rotatePart,
  turnPartSmoothly,
  type Rig,
  type TriMesh,
} from '@hone/core';
import { parseFlags, parseNumber, parsePoint } from '../args.ts';
import { rigInput } from '../io/rigInput.ts';
import { writeFileAtomic } from '../io/writeFileAtomic.ts';
import { CliError, aboutFile, type Output } from '../output.ts';
import { cutFlags, rigFlags, rigOptionsFrom, withCutFlags } from './rigOptions.ts';
import { pickCutPart } from '../../../core/src/cuts/pickCutPart.ts';
import { cutPartDepth } from '../../../core/src/cuts/cutPartDepth.ts';
import type { PoseDepth } from '../../../core/src/render/posePicture.ts';
import { attachFlags, posePiecesOf } from './posePiecesFlags.ts';

/** A deformed mesh: rest and deformed vertices `[x0, y0, ...]` (image pixels) over the same triangles. */
interface Deformed {
  rest: Float64Array;
  deformed: Float64Array;
  triangles: Uint32Array;
  /** The depth order of a rigidly turned cut part (in front of the body, the body filled where it was). */
  depth?: PoseDepth;
}

const usage =
  'pose takes one picture and one of: --at X,Y --rotate DEG [--smooth | --jointed] | --ik X,Y:TX,TY | --drag X,Y:TX,TY [--pin X,Y ...]; and -o out.png';

/**
 * `hone pose <picture> -o out.png` with one of three modes, all in picture pixels:
 * - `--at X,Y --rotate DEG`: the paper's FK — the part a click at X,Y picks turns DEG degrees (clockwise on
 *   screen) about its pivot; rigid on the contour CDT, or with `--smooth` skinned on a refined mesh
 *   (children carried, joints blended), or with `--jointed` on a refined mesh whose parts follow their bones
 *   exactly and whose seams bend (ARAP);
 * - `--ik X,Y:TX,TY`: the limb end nearest X,Y dragged to TX,TY (IK), skinned;
 * - `--drag X,Y:TX,TY [--pin X,Y ...]`: ARAP manipulation of the refined mesh (default pin: the root joint).
 * `--mesh-out mesh.json` also writes `{rest, deformed, triangles}`. `--cuts cuts.json` and `--no-inner-lines` as for
 * `rig`; with `--at`, a part a cut outlines is picked by its own bone (`pickCutPart`), drawn in front of the body
 * (`--behind`: behind it) and the body is filled in where it was. `--pieces [--min-piece-area F] [--attach P:BONE | auto]`:
 * every piece is rigged and posed (`posePiecesOf`): the piece under `--at` turns, pieces attached to a bone that turns follow.
 */
export async function runPose(args: string[], _out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, {
    at: { type: 'string' },
    rotate: { type: 'string' },
    smooth: { type: 'boolean' },
    jointed: { type: 'boolean' },
    ik: { type: 'string' },
    drag: { type: 'string' },
    pin: { type: 'string', multiple: true },
    density: { type: 'string' },
    'mesh-out': { type: 'string' },
    output: { type: 'string', short: 'o' },
    behind: { type: 'boolean' },
    ...attachFlags,
    ...rigFlags,
    ...cutFlags,
  });
  if (positionals.length !== 1) throw new CliError('', usage);
  if (!values.output) throw new CliError('', 'pose needs -o out.png');
  const modes = [values.at !== undefined || values.rotate !== undefined, values.ik !== undefined, values.drag !== undefined].filter(Boolean).length;
  if (modes !== 1) throw new CliError('', usage);
  const density = parseNumber(values.density, '--density', 1);
  const path = positionals[0];
  const { rig, picture } = await rigInput(path, await withCutFlags(rigOptionsFrom(values), values));
  if (!picture || !rig.mask) throw new CliError(path, 'pose needs a picture, not a stroke file');
  if (values.pieces) {
    const posed = await aboutFile(path, () => posePiecesOf(rig, picture, values));
    if (values['mesh-out']) await writeFileAtomic(values['mesh-out'], `${JSON.stringify(meshJson(posed))}\n`);
    await writeFileAtomic(values.output, encodePng(posed.picture));
    return;
  }
  const mask = rig.mask;
  const result = await aboutFile(path, () => {
    if (values.ik !== undefined) {
      const [x, y, tx, ty] = parseDrag(values.ik, '--ik');
      const deformation = prepareDeformation(rig, { density });
      return meshOf(deformation.mesh, dragLimbEnd(rig, deformation, x, y, tx, ty).vertices);
    }
    if (values.drag !== undefined) {
      const [x, y, tx, ty] = parseDrag(values.drag, '--drag');
      const deformation = prepareDeformation(rig, { density });
      const pins = values.pin?.length ? values.pin.flatMap((p) => parsePoint(p, '--pin')) : rootPin(rig, deformation.hierarchy.root);
      return meshOf(deformation.mesh, dragWithPins(deformation.mesh, Float64Array.from(pins), x, y, tx, ty).vertices);
    }
    const [x, y] = parsePoint(values.at, '--at');
    const angle = (parseNumber(values.rotate, '--rotate') * Math.PI) / 180;
    if (values.smooth || values.jointed) {
      const deformation = prepareDeformation(rig, { density });
      const jointed = values.jointed ? precomputeJointedSkin(deformation.mesh, rig.mesh, rig.skeleton, deformation.hierarchy) : undefined;
      return meshOf(deformation.mesh, turnPartSmoothly(rig, deformation, x, y, angle, jointed).vertices);
    }
    const part = rig.cuts.length
      ? pickCutPart(rig.skeleton, rig.mesh, rig.axis, rig.cuts, x, y, rig.loopCuts)
      : pickPart(rig.skeleton, rig.mesh, x, y, rig.loopCuts.length ? rig.loopCuts : undefined);
    const pivotX = rig.skeleton.joints[2 * part.pivotJoint];
    const pivotY = rig.skeleton.joints[2 * part.pivotJoint + 1];
    const turned = meshOf(rig.mesh, rotatePart(rig.mesh.vertices, rig.mesh.triangles, part.triangles, pivotX, pivotY, angle));
    return { ...turned, depth: cutPartDepth(rig.mesh, rig.cuts, part.triangles, values.behind ? -1 : 1) };
  });
  const posed = posePicture(picture, mask, result.rest, result.deformed, result.triangles, result.depth);
  const png = encodePng(posed);
  if (values['mesh-out']) await writeFileAtomic(values['mesh-out'], `${JSON.stringify(meshJson(result))}\n`);
  await writeFileAtomic(values.output, png);
}

function meshOf(mesh: TriMesh, deformed: Float64Array): Deformed {
  return { rest: mesh.vertices, deformed, triangles: mesh.triangles };
}

function rootPin(rig: Rig, root: number): number[] {
  return [rig.skeleton.joints[2 * root], rig.skeleton.joints[2 * root + 1]];
}

/** Reads `X,Y:TX,TY`. */
function parseDrag(text: string, flag: string): [number, number, number, number] {
  const [from, to] = text.split(':');
  if (to === undefined) throw new CliError('', `${flag} needs X,Y:TX,TY (from a point to a target, picture pixels)`, 'BAD_COORDINATES');
  return [...parsePoint(from, flag), ...parsePoint(to, flag)];
}

const round = (v: number) => Math.round(v * 1000) / 1000;

/** The `--mesh-out` JSON: `{rest: [[x, y], ...], deformed: [[x, y], ...], triangles: [[a, b, c], ...]}`. */
function meshJson({ rest, deformed, triangles }: Deformed) {
  const points = (flat: Float64Array) => Array.from({ length: flat.length / 2 }, (_, i) => [round(flat[2 * i]), round(flat[2 * i + 1])]);
  return {
    rest: points(rest),
    deformed: points(deformed),
    triangles: Array.from({ length: triangles.length / 3 }, (_, t) => [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]]),
  };
}
