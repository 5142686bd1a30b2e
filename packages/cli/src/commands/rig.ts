import { rigToJson } from '@hone/core';
import { parseFlags } from '../args.ts';
import { rigInput } from '../io/rigInput.ts';
import { writeFileAtomic } from '../io/writeFileAtomic.ts';
import { CliError, type Output } from '../output.ts';
import { cutFlags, pieceFlags, rigFlags, rigOptionsFrom, withCutFlags } from './rigOptions.ts';

/**
 * `hone rig <input> [-o rig.json] [--detail D] [--no-bends] [--no-holes] [--loop-cut X,Y ...] [--pieces [--min-piece-area F]]
 * [--cuts cuts.json] [--no-inner-lines]`: writes the hone-rig JSON (with `--pieces`, the other pieces under `pieces`; the
 * top level stays the main piece; the cuts made, from the file and the drawing's inner lines, under `cuts`).
 */
export async function runRig(args: string[], out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, { output: { type: 'string', short: 'o' }, ...rigFlags, ...pieceFlags, ...cutFlags });
  if (positionals.length !== 1) throw new CliError('', 'rig takes one input: hone rig <picture-or-stroke.json> [-o rig.json]');
  const { rig } = await rigInput(positionals[0], await withCutFlags(rigOptionsFrom(values), values));
  const text = `${JSON.stringify(rigToJson(rig))}\n`;
  if (values.output) await writeFileAtomic(values.output, text);
  else out.stdout(text);
}
