import { attachPiece, posePicture, type Picture, type Rig } from '@hone/core';
import { posePieces } from '../../../core/src/pieces/posePieces.ts';
import type { PieceAttachment } from '../../../core/src/pipeline/attachPiece.ts';
import { parseNumber, parsePoint } from '../args.ts';
import { CliError } from '../output.ts';

/**
 * The piece flags of `pose`: `--pieces` (rig every piece, not only the main one; `--min-piece-area F` the speck
 * threshold, as for `rig`) and `--attach P:BONE` (repeatable: hang piece P, 1 = the largest after the main piece,
 * on bone BONE of the main piece, as numbered in `hone rig --pieces` JSON) or `--attach auto` (every other piece on
 * the main piece's bone nearest its centroid: a hat on the head, a sword on the arm that holds it).
 */
export const attachFlags = {
  pieces: { type: 'boolean' },
  'min-piece-area': { type: 'string' },
  attach: { type: 'string', multiple: true },
} as const;

/** Parsed flags `posePiecesOf` reads. */
export interface PoseFlagValues {
  at?: string;
  rotate?: string;
  smooth?: boolean;
  attach?: string[];
}

/**
 * Poses every piece of a rig built with `pieces: true`: the piece under `--at` turns by `--rotate` degrees (the
 * paper's rigid pick on that piece), the pieces `--attach` hangs on a bone that turns follow it, the rest stay.
 * @returns The posed picture (the background filled where any piece moved) and the merged mesh for `--mesh-out`.
 * @throws CliError `BAD_ARGUMENT` for a mode other than `--at --rotate`, or a bad `--attach`; HoneError from core.
 */
export function posePiecesOf(rig: Rig, picture: Picture, values: PoseFlagValues) {
  if (values.at === undefined || values.rotate === undefined || values.smooth) {
    throw new CliError('', '--pieces poses with --at X,Y --rotate DEG (rigid, the paper\'s pick on the piece under the click)');
  }
  const [x, y] = parsePoint(values.at, '--at');
  const angle = (parseNumber(values.rotate, '--rotate') * Math.PI) / 180;
  const attachments = attachmentsOf(rig, values.attach ?? []);
  const posed = posePieces({ pieces: rig.pieces, attachments }, x, y, angle);
  const mask = rig.piecesMask ?? rig.mask!;
  return { ...posed, picture: posePicture(picture, mask, posed.rest, posed.deformed, posed.triangles) };
}

/** The attachments the `--attach` flags ask for, in order (`auto`: every other piece on the main piece's nearest bone). */
function attachmentsOf(rig: Rig, flags: readonly string[]): PieceAttachment[] {
  const out: PieceAttachment[] = [];
  for (const flag of flags) {
    if (flag === 'auto') {
      for (let p = 1; p < rig.pieces.length; p++) if (rig.pieces[0].skeleton.bones.length > 0) out.push(attachPiece(rig, p, 0, -1));
      continue;
    }
    const match = /^(\d+):(\d+)$/.exec(flag.trim());
    if (!match) throw new CliError('', `--attach needs P:BONE (piece and bone numbers) or auto, got "${flag}"`);
    out.push(attachPiece(rig, Number(match[1]), 0, Number(match[2])));
  }
  return out;
}
