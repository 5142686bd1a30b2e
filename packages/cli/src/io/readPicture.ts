import { readFile } from 'node:fs/promises';
import sharp from 'sharp';
import { HoneError, defaultMaxPixels, type Picture } from '@hone/core';

/** Picture formats `hone` reads. */
export const supportedFormats = ['png', 'jpeg', 'gif', 'webp'] as const;

/**
 * Reads and decodes a picture file to straight RGBA (first frame of an animation).
 * @throws HoneError `EMPTY_FILE`, `NOT_A_PICTURE`, `UNSUPPORTED_FORMAT`, `TRUNCATED_FILE`, `PICTURE_TOO_LARGE`.
 */
export async function readPicture(path: string, maxPixels = defaultMaxPixels): Promise<Picture> {
  return decodePicture(await readBytes(path), maxPixels);
}

/** Reads a whole file, turning a missing or empty file into a `HoneError`. */
export async function readBytes(path: string): Promise<Uint8Array> {
  let bytes: Buffer;
  try {
    bytes = await readFile(path);
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    throw new HoneError('BAD_ARGUMENT', code === 'ENOENT' ? 'no such file' : code === 'EISDIR' ? 'is a folder, not a file' : `cannot read (${code})`);
  }
  if (bytes.length === 0) throw new HoneError('EMPTY_FILE', 'the file is empty');
  return bytes;
}

/**
 * Decodes picture bytes to straight RGBA.
 * @throws HoneError as `readPicture`.
 */
export async function decodePicture(bytes: Uint8Array, maxPixels = defaultMaxPixels): Promise<Picture> {
  const format = sniffFormat(bytes);
  if (format === undefined) throw new HoneError('NOT_A_PICTURE', 'not a picture (expected png, jpg, gif or webp)');
  if (!(supportedFormats as readonly string[]).includes(format)) {
    throw new HoneError('UNSUPPORTED_FORMAT', `${format} pictures are not supported (use png, jpg, gif or webp)`);
  }
  let width = 0;
  let height = 0;
  try {
    const meta = await sharp(bytes, { limitInputPixels: false }).metadata();
    width = meta.width ?? 0;
    height = meta.height ?? 0;
  } catch {
    throw new HoneError('TRUNCATED_FILE', `the ${format} file is damaged or truncated`);
  }
  if (width * height > maxPixels) {
    throw new HoneError('PICTURE_TOO_LARGE', `the picture is ${width}×${height}; the limit is ${maxPixels} pixels (4096×4096)`);
  }
  try {
    const { data, info } = await sharp(bytes, { failOn: 'truncated', animated: false })
      .ensureAlpha()
      .raw()
      .toBuffer({ resolveWithObject: true });
    return { width: info.width, height: info.height, data: new Uint8Array(data.buffer, data.byteOffset, data.length) };
  } catch {
    throw new HoneError('TRUNCATED_FILE', `the ${format} file is damaged or truncated`);
  }
}

/** Recognises a file's format from its first bytes; undefined when it is no known picture format. */
export function sniffFormat(bytes: Uint8Array): string | undefined {
  const starts = (...sig: number[]) => sig.every((b, i) => bytes[i] === b);
  const ascii = (from: number, text: string) => [...text].every((c, i) => bytes[from + i] === c.charCodeAt(0));
  if (starts(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a)) return 'png';
  if (starts(0xff, 0xd8, 0xff)) return 'jpeg';
  if (ascii(0, 'GIF87a') || ascii(0, 'GIF89a')) return 'gif';
  if (ascii(0, 'RIFF') && ascii(8, 'WEBP')) return 'webp';
  if (ascii(0, 'BM')) return 'bmp';
  if (starts(0x49, 0x49, 0x2a, 0x00) || starts(0x4d, 0x4d, 0x00, 0x2a)) return 'tiff';
  if (ascii(4, 'ftyp')) return ascii(8, 'avif') || ascii(8, 'avis') ? 'avif' : 'heif';
  if (ascii(0, '%PDF')) return 'pdf';
  const head = new TextDecoder().decode(bytes.subarray(0, 256)).trimStart();
  if (head.startsWith('<svg') || (head.startsWith('<?xml') && head.includes('<svg'))) return 'svg';
  return undefined;
}
