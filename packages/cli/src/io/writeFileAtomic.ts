import { rename, rm, writeFile } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import { CliError } from '../output.ts';

/**
 * Writes a file all at once: to a temporary file beside it, then renamed, so no half-written file is ever left.
 * @throws CliError `CANNOT_WRITE` naming the file when the folder is missing or not writable.
 */
export async function writeFileAtomic(path: string, data: string | Uint8Array): Promise<void> {
  const temporary = join(dirname(path), `.${basename(path)}.${process.pid}.${Date.now()}.tmp`);
  try {
    await writeFile(temporary, data);
    await rename(temporary, path);
  } catch (error) {
    await rm(temporary, { force: true });
    const code = (error as NodeJS.ErrnoException).code;
    const why = code === 'ENOENT' ? 'its folder does not exist' : code === 'EACCES' || code === 'EPERM' ? 'permission denied' : code === 'EISDIR' ? 'it is a folder' : `${code ?? 'unknown error'}`;
    throw new CliError(path, `cannot write the file: ${why}`, 'CANNOT_WRITE');
  }
}
