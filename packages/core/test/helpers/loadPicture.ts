// Test-only picture loading (node + sharp); core itself never touches files.
import sharp from 'sharp';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, resolve } from 'node:path';
import type { Mask, Picture } from '../../src/types.ts';

/** Absolute path of ../shared/data (beside the repository). */
export const dataDir = resolve(dirname(fileURLToPath(import.meta.url)), '../../../../../shared/data');

/** Decodes any picture file to straight RGBA. */
export async function loadPicture(path: string): Promise<Picture> {
  const { data, info } = await sharp(readFileSync(path)).ensureAlpha().raw().toBuffer({ resolveWithObject: true });
  return { width: info.width, height: info.height, data: new Uint8Array(data.buffer, data.byteOffset, data.length) };
}

/** Loads a grey mask PNG (0 / 255) as a 0/1 Mask. */
export async function loadMask(path: string): Promise<Mask> {
  const { data, info } = await sharp(readFileSync(path)).greyscale().raw().toBuffer({ resolveWithObject: true });
  const out = new Uint8Array(info.width * info.height);
  for (let i = 0; i < out.length; i++) out[i] = data[i * info.channels] > 127 ? 1 : 0;
  return { width: info.width, height: info.height, data: out };
}

/** The four annotated drawings and the kenney sprites. */
export const drawingNames = ['char1', 'char2', 'char3', 'char4'] as const;
export const kenneyNames = [
  'adventurer_cheer1', 'adventurer_jump', 'bunny1_jump', 'bunny1_stand', 'flyMan_stand', 'ladyBug_walk',
  'mouse_walk', 'player_stand', 'player_walk1', 'soldier_walk1', 'spikeMan_walk1', 'zombie_stand',
] as const;
export const drawingPath = (name: string, file: string) => resolve(dataDir, 'animated-drawings/characters', name, file);
export const kenneyPath = (name: string) => resolve(dataDir, 'kenney', `${name}.png`);
