import { HoneError } from '../errors.ts';
import { migrateProject } from './migrateProject.ts';
import { projectSchema, type Project } from './projectSchema.ts';
import { base64ToBytes } from './base64ToBytes.ts';
import { pngSize } from './pngSize.ts';

/**
 * Reads a project file: JSON, migrated to the current version, checked against the schema (zod).
 * @param text The file's text.
 * @returns The project (plain data).
 * @throws HoneError `NOT_A_PROJECT` naming the problem: not JSON, not a Hone project, from a newer Hone,
 *   or damaged (the first schema problem with its path, e.g. `animation.duration: ...`; a picture that is not a PNG
 *   of the stated size).
 * @example const project = parseProject(await file.text())
 */
export function parseProject(text: string): Project {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    throw new HoneError('NOT_A_PROJECT', `damaged: not valid JSON (${(error as Error).message.split('\n')[0]})`);
  }
  const migrated = migrateProject(value);
  const result = projectSchema.safeParse(migrated);
  if (!result.success) {
    const issue = result.error.issues[0];
    const where = issue.path.length > 0 ? issue.path.join('.') : 'file';
    throw new HoneError('NOT_A_PROJECT', `damaged: ${where}: ${issue.message}`);
  }
  const project = result.data;
  const size = pngSize(base64ToBytes(project.picture.data));
  if (!size) throw new HoneError('NOT_A_PROJECT', 'damaged: the picture is not a PNG');
  if (size.width !== project.picture.width || size.height !== project.picture.height) {
    throw new HoneError('NOT_A_PROJECT', `damaged: the picture is ${size.width}×${size.height}, the file says ${project.picture.width}×${project.picture.height}`);
  }
  return project;
}
