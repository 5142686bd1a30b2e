import { HoneError } from '../errors.ts';

/**
 * Bytes of a base64 string (standard alphabet; a `data:...;base64,` prefix is accepted and dropped).
 * @throws HoneError `NOT_A_PROJECT` when the text is not base64.
 * @example base64ToBytes('aGk=') // Uint8Array [104, 105]
 */
export function base64ToBytes(text: string): Uint8Array {
  const comma = text.startsWith('data:') ? text.indexOf(',') : -1;
  const body = (comma >= 0 ? text.slice(comma + 1) : text).replace(/\s+/g, '');
  let binary: string;
  try {
    binary = atob(body);
  } catch {
    throw new HoneError('NOT_A_PROJECT', 'damaged: the picture is not valid base64');
  }
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
