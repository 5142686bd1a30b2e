import type { RigOptions } from '@hone/core';
import { parseCuts } from '../../../core/src/cuts/parseCuts.ts';
import { parseNumber, parsePoint } from '../args.ts';
import { readBytes } from '../io/readPicture.ts';
import { CliError, aboutFile } from '../output.ts';

/**
 * The pipeline flags shared by `rig`, `pose`, `bench`, `export` and `project`; each maps onto a `RigOptions` field:
 * `--detail D`, `--no-bends`, `--holes` (honour the shape's holes, the default: the CDT leaves them empty, the
 * skeleton loops round them; see `RigOptions.holes`) or `--no-holes` (fill them: the paper's outer-contour-only CDT),
 * `--open-contacts` (open each small hole where two parts touch into the outline, the default for rigs built from a
 * picture; see `RigOptions.openContacts`) or `--no-open-contacts` (keep it a hole: the skeleton loops round it).
 */
export const rigFlags = {
  detail: { type: 'string' },
  'no-bends': { type: 'boolean' },
  holes: { type: 'boolean' },
  'no-holes': { type: 'boolean' },
  'open-contacts': { type: 'boolean' },
  'no-open-contacts': { type: 'boolean' },
} as const;

/**
 * The flags only `rig` takes: `--loop-cut X,Y` (repeatable: cut the skeleton's loop nearest X,Y there for picking,
 * recorded as the JSON's `loopCuts`, instead of where each loop is thinnest), `--pieces` (keep every piece, not only the main one) and `--min-piece-area F` (with `--pieces`: the speck threshold, a fraction of the largest piece).
 */
export const pieceFlags = {
  'loop-cut': { type: 'string', multiple: true },
  pieces: { type: 'boolean' },
  'min-piece-area': { type: 'string' },
} as const;

/**
 * The cut flags of `rig` and `pose`: `--cuts cuts.json` (cut strokes `[[[x, y], ...], ...]`, picture pixels: where
 * one runs inside the shape it slits the mesh, so the part it outlines becomes a limb of its own) and
 * `--no-inner-lines` (do not use the lines drawn inside a drawing's outline as cuts; they are used by default).
 */
export const cutFlags = {
  cuts: { type: 'string' },
  'no-inner-lines': { type: 'boolean' },
} as const;

/** Parsed cut flags. */
export interface CutFlagValues {
  cuts?: string;
  'no-inner-lines'?: boolean;
}

/**
 * Adds the cut flags to `RigOptions`, reading the cuts file.
 * @throws CliError `BAD_CUTS` (about the file) when the file is not JSON or not a list of polylines.
 */
export async function withCutFlags(options: RigOptions, values: CutFlagValues): Promise<RigOptions> {
  const out: { -readonly [K in keyof RigOptions]: RigOptions[K] } = { ...options, innerLines: values['no-inner-lines'] !== true };
  const path = values.cuts;
  if (path === undefined) return out;
  out.cuts = await aboutFile(path, async () => {
    const text = new TextDecoder().decode(await readBytes(path));
    let value: unknown;
    try {
      value = JSON.parse(text);
    } catch {
      throw new CliError(path, 'not JSON: a cuts file is [[[x, y], ...], ...]', 'BAD_CUTS');
    }
    return parseCuts(value, 'the file');
  });
  return out;
}

/** Parsed pipeline flags. */
export interface RigFlagValues {
  detail?: string;
  'no-bends'?: boolean;
  holes?: boolean;
  'no-holes'?: boolean;
  'open-contacts'?: boolean;
  'no-open-contacts'?: boolean;
  'loop-cut'?: string[];
  pieces?: boolean;
  'min-piece-area'?: string;
}

/** Turns parsed pipeline flags into `RigOptions`. */
export function rigOptionsFrom(values: RigFlagValues): RigOptions {
  const detail = parseNumber(values.detail, '--detail', 0.5);
  if (detail < 0 || detail > 1) throw new CliError('', `--detail must lie in [0, 1], got ${detail}`);
  const options: { -readonly [K in keyof RigOptions]: RigOptions[K] } = { detail, skeleton: { bendJoints: !values['no-bends'] }, holes: values['no-holes'] !== true };
  if (values.holes && values['no-holes']) throw new CliError('', 'give --holes or --no-holes, not both');
  if (values['open-contacts'] && values['no-open-contacts']) throw new CliError('', 'give --open-contacts or --no-open-contacts, not both');
  if (values['no-open-contacts']) options.openContacts = false;
  if (values['loop-cut']?.length) options.loopCuts = Float64Array.from(values['loop-cut'].flatMap((p) => parsePoint(p, '--loop-cut')));
  if (values.pieces) {
    options.pieces = true;
    const minPieceArea = parseNumber(values['min-piece-area'], '--min-piece-area', 0.02);
    if (!(minPieceArea >= 0 && minPieceArea <= 1)) throw new CliError('', `--min-piece-area must lie in [0, 1], got ${minPieceArea}`);
    options.minPieceArea = minPieceArea;
  }
  return options;
}
