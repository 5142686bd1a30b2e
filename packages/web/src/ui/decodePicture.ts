import type { EditorError } from '../editor/PipelineService.ts';

/** Largest picture the editor opens: 4096 × 4096 pixels' worth, no side longer than 8192. */
export const maxPixels = 4096 * 4096;
export const maxSide = 8192;

/**
 * Decodes a file into a bitmap at full resolution, checking its size before the full decode.
 * Rejects with an `EditorError`: EMPTY_FILE, NOT_A_PICTURE, PICTURE_TOO_LARGE.
 */
export async function decodePicture(blob: Blob, name: string, textureLimit: number): Promise<ImageBitmap> {
  if (blob.size === 0) throw error('EMPTY_FILE', `“${name}” is empty.`);
  const url = URL.createObjectURL(blob);
  try {
    const img = new Image();
    img.src = url;
    const loaded = await new Promise<boolean>((resolve) => {
      img.onload = () => resolve(true);
      img.onerror = () => resolve(false);
    });
    if (!loaded || img.naturalWidth === 0) throw error('NOT_A_PICTURE', `“${name}” is not a picture this browser can read (PNG, JPEG, GIF, WebP…).`);
    const w = img.naturalWidth, h = img.naturalHeight;
    const side = Math.min(maxSide, textureLimit);
    if (w * h > maxPixels || Math.max(w, h) > side) {
      throw error('PICTURE_TOO_LARGE', `“${name}” is ${w}×${h} pixels: too large. The limit is 4096×4096 pixels (16.8 million), no side over ${side}.`);
    }
    return await createImageBitmap(img, { premultiplyAlpha: 'premultiply' });
  } finally {
    URL.revokeObjectURL(url);
  }
}

function error(code: string, message: string): EditorError {
  return { code, message };
}
