import { isHoneError } from '@hone/core';

/** Where a command writes: stdout and stderr, swapped for buffers in tests. */
export interface Output {
  stdout(text: string): void;
  stderr(text: string): void;
}

/** A user-facing failure of the command line: printed as one line naming its subject (usually a file). */
export class CliError extends Error {
  readonly subject: string;
  readonly code: string;
  constructor(subject: string, message: string, code = 'BAD_ARGUMENT') {
    super(message);
    this.name = 'CliError';
    this.subject = subject;
    this.code = code;
  }
}

/** Runs `work`, tagging any HoneError it throws with the file it was about. */
export async function aboutFile<T>(file: string, work: () => Promise<T> | T): Promise<T> {
  try {
    return await work();
  } catch (error) {
    if (isHoneError(error)) throw new CliError(file, error.message, error.code);
    throw error;
  }
}
