import { buildRig, buildRigFromStroke, type Picture, type Rig, type RigOptions } from '@hone/core';
import { readBytes, decodePicture } from './readPicture.ts';
import { readStroke } from './readStroke.ts';
import { aboutFile } from '../output.ts';

/** A rig with the picture it came from (absent for a stroke). */
export interface RiggedInput {
  readonly rig: Rig;
  readonly picture?: Picture;
}

/**
 * Reads a picture or a stroke file (`.json`, or any file starting with `{`) and runs the pipeline on it.
 * Every HoneError is reported against the file's name.
 */
export async function rigInput(path: string, options: RigOptions): Promise<RiggedInput> {
  return aboutFile(path, async () => {
    const bytes = await readBytes(path);
    if (isStrokeFile(path, bytes)) {
      const stroke = readStroke(new TextDecoder().decode(bytes));
      return { rig: buildRigFromStroke(stroke.points, stroke.width, stroke.height, options) };
    }
    const picture = await decodePicture(bytes, options.maxPixels);
    return { rig: buildRig(picture, options), picture };
  });
}

function isStrokeFile(path: string, bytes: Uint8Array): boolean {
  if (path.toLowerCase().endsWith('.json')) return true;
  let i = 0;
  while (i < bytes.length && (bytes[i] === 0x20 || bytes[i] === 0x0a || bytes[i] === 0x0d || bytes[i] === 0x09)) i++;
  return bytes[i] === 0x7b; // '{'
}
