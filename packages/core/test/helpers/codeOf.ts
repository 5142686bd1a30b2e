import { isHoneError } from '../../src/errors.ts';

/** The HoneError code `run` throws: '' when it returns, 'other' for an error that is not a HoneError. */
export function codeOf(run: () => unknown): string {
  try {
    run();
  } catch (error) {
    return isHoneError(error) ? error.code : 'other';
  }
  return '';
}
