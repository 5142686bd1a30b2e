import UPNG from 'upng-js';
import type { Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import type { Project } from './projectSchema.ts';
import { base64ToBytes } from './base64ToBytes.ts';

/**
 * Decodes a project's picture to straight RGBA (upng-js, pure).
 * @param project A project from `parseProject` or `createProject`.
 * @returns The picture.
 * @throws HoneError `NOT_A_PROJECT` when the PNG is damaged.
 * @example const picture = projectPicture(parseProject(text)); buildRig(picture, rigOptions)
 */
export function projectPicture(project: Project): Picture {
  const bytes = base64ToBytes(project.picture.data);
  try {
    const png = UPNG.decode(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer);
    const data = new Uint8Array(UPNG.toRGBA8(png)[0]);
    if (data.length !== png.width * png.height * 4) throw new Error('size');
    return { width: png.width, height: png.height, data };
  } catch {
    throw new HoneError('NOT_A_PROJECT', 'damaged: the picture cannot be decoded');
  }
}
