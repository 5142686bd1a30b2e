import type { Mask, Picture } from '../types.ts';
import { HoneError } from '../errors.ts';
import { dilateMask } from '../render/dilateMask.ts';

/**
 * The character alone: the picture with every pixel outside its mask (dilated by `radius` px, so the
 * anti-aliased edge pixels go along) made fully transparent. The texture exports draw and embed.
 * @param picture Straight RGBA.
 * @param mask Its foreground mask, same size (1 = character).
 * @param radius Dilation in whole pixels (default 1).
 * @returns A new picture of the same size, straight RGBA.
 * @throws HoneError `BAD_ARGUMENT` when the mask's size differs.
 * @example const texture = cutoutTexture(picture, rig.mask!)
 */
export function cutoutTexture(picture: Picture, mask: Mask, radius = 1): Picture {
  const { width, height } = picture;
  if (mask.width !== width || mask.height !== height) throw new HoneError('BAD_ARGUMENT', `mask is ${mask.width}×${mask.height}, picture is ${width}×${height}`);
  const keep = dilateMask(mask.data, width, height, radius);
  const data = new Uint8Array(picture.data);
  for (let i = 0; i < keep.length; i++) if (!keep[i]) data[4 * i + 3] = 0;
  return { width, height, data };
}
