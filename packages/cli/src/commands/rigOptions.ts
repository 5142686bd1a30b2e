import type { RigOptions } from '@hone/core';
import { parseNumber } from '../args.ts';
import { CliError } from '../output.ts';

/** The pipeline flags shared by `rig`, `pose` and `bench`; each maps one-to-one onto a `RigOptions` field. */
export const rigFlags = {
  detail: { type: 'string' },
  'no-bends': { type: 'boolean' },
} as const;

/** Turns parsed pipeline flags into `RigOptions`. */
export function rigOptionsFrom(values: { detail?: string; 'no-bends'?: boolean }): RigOptions {
  const detail = parseNumber(values.detail, '--detail', 0.5);
  if (detail < 0 || detail > 1) throw new CliError('', `--detail must lie in [0, 1], got ${detail}`);
  return { detail, skeleton: { bendJoints: !values['no-bends'] } };
}
