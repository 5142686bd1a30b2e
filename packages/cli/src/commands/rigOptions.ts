import type { RigOptions } from '@hone/core';
import { parseNumber, parsePoint } from '../args.ts';
import { CliError } from '../output.ts';

/**
 * The pipeline flags shared by `rig`, `pose`, `bench`, `export` and `project`; each maps onto a `RigOptions` field:
 * `--detail D`, `--no-bends`, `--holes` (honour the shape's holes: the CDT leaves them empty, the skeleton loops
 * round them; see `RigOptions.holes`) or `--no-holes` (fill them: the paper's outer-contour-only CDT, the default).
 */
export const rigFlags = {
  detail: { type: 'string' },
  'no-bends': { type: 'boolean' },
  holes: { type: 'boolean' },
  'no-holes': { type: 'boolean' },
} as const;

/**
 * The flags only `rig` takes: `--loop-cut X,Y` (repeatable: cut the skeleton's loop nearest X,Y there for picking,
 * recorded as the JSON's `loopCuts`, instead of where each loop is thinnest), `--pieces` (keep every piece, not only
 * the main one) and `--min-piece-area F` (with `--pieces`: the speck threshold, a fraction of the largest piece).
 */
export const pieceFlags = {
  'loop-cut': { type: 'string', multiple: true },
  pieces: { type: 'boolean' },
  'min-piece-area': { type: 'string' },
} as const;

/** Parsed pipeline flags. */
export interface RigFlagValues {
  detail?: string;
  'no-bends'?: boolean;
  holes?: boolean;
  'no-holes'?: boolean;
  'loop-cut'?: string[];
  pieces?: boolean;
  'min-piece-area'?: string;
}

/** Turns parsed pipeline flags into `RigOptions`. */
export function rigOptionsFrom(values: RigFlagValues): RigOptions {
  const detail = parseNumber(values.detail, '--detail', 0.5);
  if (detail < 0 || detail > 1) throw new CliError('', `--detail must lie in [0, 1], got ${detail}`);
  const options: { -readonly [K in keyof RigOptions]: RigOptions[K] } = { detail, skeleton: { bendJoints: !values['no-bends'] }, holes: values.holes === true };
  if (values.holes && values['no-holes']) throw new CliError('', 'give --holes or --no-holes, not both');
  if (values['loop-cut']?.length) options.loopCuts = Float64Array.from(values['loop-cut'].flatMap((p) => parsePoint(p, '--loop-cut')));
  if (values.pieces) {
    options.pieces = true;
    const minPieceArea = parseNumber(values['min-piece-area'], '--min-piece-area', 0.02);
    if (!(minPieceArea >= 0 && minPieceArea <= 1)) throw new CliError('', `--min-piece-area must lie in [0, 1], got ${minPieceArea}`);
    options.minPieceArea = minPieceArea;
  }
  return options;
}
