// Runs hone commands in-process on temporary files and captures their output.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import sharp from 'sharp';
import { main } from '../src/main.ts';
import type { Picture } from '@hone/core';

export interface RunResult {
  code: number;
  stdout: string;
  stderr: string;
}

/** Runs `hone <args>` in this process. */
export async function hone(...args: string[]): Promise<RunResult> {
  let stdout = '';
  let stderr = '';
  const code = await main(args, { stdout: (t) => void (stdout += t), stderr: (t) => void (stderr += t) });
  return { code, stdout, stderr };
}

/** A fresh temporary folder. */
export function temporaryFolder(): string {
  return mkdtempSync(join(tmpdir(), 'hone-cli-'));
}

/** Writes a picture as PNG and returns its path. */
export async function writePng(folder: string, name: string, picture: Picture): Promise<string> {
  const path = join(folder, name);
  const bytes = await sharp(Buffer.from(picture.data), { raw: { width: picture.width, height: picture.height, channels: 4 } }).png().toBuffer();
  writeFileSync(path, bytes);
  return path;
}
