import { readFile } from 'node:fs/promises';
import { pickPart, rigFromJson } from '@hone/core';
import { parseFlags, parsePoint } from '../args.ts';
import { CliError, aboutFile, type Output } from '../output.ts';

/** `hone pick <rig.json> --at X,Y`: prints the picked bone, pivot, tip, region triangles and fallback flag. */
export async function runPick(args: string[], out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, { at: { type: 'string' } });
  if (positionals.length !== 1) throw new CliError('', 'pick takes one rig file: hone pick <rig.json> --at X,Y');
  const [x, y] = parsePoint(values.at, '--at');
  const path = positionals[0];
  const result = await aboutFile(path, async () => {
    let text: string;
    try {
      text = await readFile(path, 'utf8');
    } catch {
      throw new CliError(path, 'cannot read the file', 'BAD_ARGUMENT');
    }
    let value: unknown;
    try {
      value = JSON.parse(text);
    } catch {
      throw new CliError(path, 'not a hone rig: not JSON', 'NOT_A_RIG');
    }
    const rig = rigFromJson(value, path);
    const part = pickPart(rig.skeleton, rig.mesh, x, y, rig.loopCuts.length ? rig.loopCuts : undefined);
    const joint = (j: number) => [rig.skeleton.joints[2 * j], rig.skeleton.joints[2 * j + 1]];
    return { bone: part.bone, pivot: joint(part.pivotJoint), tip: joint(part.tipJoint), triangles: Array.from(part.triangles), fallback: part.fallback };
  });
  out.stdout(`${JSON.stringify(result)}\n`);
}
