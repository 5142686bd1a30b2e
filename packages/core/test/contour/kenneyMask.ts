// Test-only: a kenney sprite's alpha as a mask.
import type { Mask } from '../../src/types.ts';
import { kenneyPath, loadPicture } from '../helpers/loadPicture.ts';

/** The sprite's alpha thresholded at 127: the mask the alpha method would give. */
export async function kenneyMask(name: string): Promise<Mask> {
  const pic = await loadPicture(kenneyPath(name));
  const data = new Uint8Array(pic.width * pic.height);
  for (let i = 0; i < data.length; i++) data[i] = pic.data[4 * i + 3] > 127 ? 1 : 0;
  return { width: pic.width, height: pic.height, data };
}
