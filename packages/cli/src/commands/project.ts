import {
  buildRig,
  createMotion,
  motionNames,
  type MotionName,
  buildBoneHierarchy,
  createProject,
  serializeProject,
  encodePng,
} from '@hone/core';
import { parseFlags } from '../args.ts';
import { decodePicture, readBytes } from '../io/readPicture.ts';
import { writeFileAtomic } from '../io/writeFileAtomic.ts';
import { CliError, aboutFile, type Output } from '../output.ts';
import { rigFlags, rigOptionsFrom } from './rigOptions.ts';

/** `hone project <picture> -o char.hone.json [--motion M] [--detail D] [--no-bends]`: a new project file. */
export async function runProject(args: string[], _out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, { output: { type: 'string', short: 'o' }, motion: { type: 'string' }, ...rigFlags });
  if (positionals.length !== 1) throw new CliError('', 'project takes one picture: hone project <picture> -o char.hone.json');
  if (!values.output) throw new CliError('', 'project needs -o char.hone.json');
  const motion = values.motion as MotionName | undefined;
  if (motion !== undefined && !motionNames.includes(motion)) throw new CliError('', `--motion must be one of ${motionNames.join(', ')}`);
  const options = rigOptionsFrom(values);
  const path = positionals[0];
  const text = await aboutFile(path, async () => {
    const bytes = await readBytes(path);
    const picture = await decodePicture(bytes);
    // Stored as an 8-bit RGBA PNG whatever came in, so every reader (core's pure decoder too) opens it.
    const png = encodePng(picture);
    let animation = null;
    if (motion) {
      const { skeleton } = buildRig(picture, options);
      animation = createMotion(motion, skeleton, buildBoneHierarchy(skeleton)).animation;
    }
    return serializeProject(createProject({ png, detail: options.detail, bendJoints: options.skeleton?.bendJoints ?? true, animation }));
  });
  await writeFileAtomic(values.output, text);
}
