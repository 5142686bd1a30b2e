import type { Project } from './projectSchema.ts';

/**
 * The project as JSON text (2-space indented, the picture's base64 on one line), ending with a newline.
 * @example await writeFileAtomic('char.hone.json', serializeProject(project))
 */
export function serializeProject(project: Project): string {
  return `${JSON.stringify(project, null, 2)}\n`;
}
