import { pickPart, posePicture, rotatePart } from '@hone/core';
import { parseFlags, parseNumber, parsePoint } from '../args.ts';
import { encodePng } from '../io/encodePng.ts';
import { rigInput } from '../io/rigInput.ts';
import { writeFileAtomic } from '../io/writeFileAtomic.ts';
import { CliError, aboutFile, type Output } from '../output.ts';
import { rigFlags, rigOptionsFrom } from './rigOptions.ts';

/**
 * `hone pose <picture> --at X,Y --rotate DEG -o out.png`: the picture with the part a click at X,Y picks
 * turned by DEG degrees about its pivot (positive = clockwise on screen), same size as the input.
 */
export async function runPose(args: string[], _out: Output): Promise<void> {
  const { values, positionals } = parseFlags(args, {
    at: { type: 'string' },
    rotate: { type: 'string' },
    output: { type: 'string', short: 'o' },
    ...rigFlags,
  });
  if (positionals.length !== 1) throw new CliError('', 'pose takes one picture: hone pose <picture> --at X,Y --rotate DEG -o out.png');
  if (!values.output) throw new CliError('', 'pose needs -o out.png');
  const [x, y] = parsePoint(values.at, '--at');
  const degrees = parseNumber(values.rotate, '--rotate');
  const path = positionals[0];
  const { rig, picture } = await rigInput(path, rigOptionsFrom(values));
  if (!picture || !rig.mask) throw new CliError(path, 'pose needs a picture, not a stroke file');
  const posed = await aboutFile(path, () => {
    const part = pickPart(rig.skeleton, rig.mesh, x, y);
    const pivotX = rig.skeleton.joints[2 * part.pivotJoint];
    const pivotY = rig.skeleton.joints[2 * part.pivotJoint + 1];
    const deformed = rotatePart(rig.mesh.vertices, rig.mesh.triangles, part.triangles, pivotX, pivotY, (degrees * Math.PI) / 180);
    return posePicture(picture, rig.mask!, rig.mesh.vertices, deformed, rig.mesh.triangles);
  });
  await writeFileAtomic(values.output, await encodePng(posed));
}
