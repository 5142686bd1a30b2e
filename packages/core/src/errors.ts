/**
 * Stable error codes. A user's mistake or a bad file raises a `HoneError` with one of these; the CLI
 * prints `hone: <code>: <message>` on one line and exits non-zero. Codes never change meaning.
 */
export type HoneErrorCode =
  | 'EMPTY_FILE'
  | 'TRUNCATED_FILE'
  | 'NOT_A_PICTURE'
  | 'UNSUPPORTED_FORMAT'
  | 'PICTURE_TOO_LARGE'
  | 'NO_FOREGROUND'
  | 'ALL_FOREGROUND'
  | 'TOO_FEW_POINTS'
  | 'BAD_COORDINATES'
  | 'SELF_CROSSING_STROKE'
  | 'NOT_A_RIG'
  | 'NOT_A_STROKE'
  | 'TRIANGULATION_FAILED'
  | 'NO_SKELETON'
  | 'BAD_ARGUMENT'
  | 'NOT_A_PROJECT'
  | 'BAD_CUTS';

/** A domain error: something about the user's input, with a stable `code`. */
export class HoneError extends Error {
  /** The stable code, e.g. `NO_FOREGROUND`. */
  readonly code: HoneErrorCode;
  constructor(code: HoneErrorCode, message: string) {
    super(message);
    this.name = 'HoneError';
    this.code = code;
  }
}

/** True when `value` is a `HoneError` (also across module copies, by shape). */
export function isHoneError(value: unknown): value is HoneError {
  return value instanceof HoneError || (value instanceof Error && value.name === 'HoneError' && typeof (value as HoneError).code === 'string');
}
