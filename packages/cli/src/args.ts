import { parseArgs, type ParseArgsConfig } from 'node:util';
import { CliError } from './output.ts';

/** Parses a command's flags with node's parseArgs, turning its errors into one-line CLI errors. */
export function parseFlags<T extends NonNullable<ParseArgsConfig['options']>>(args: string[], options: T) {
  // A negative number after a flag is its value (`--rotate -60`), not another flag.
  const joined: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const next = args[i + 1];
    if (args[i].startsWith('--') && !args[i].includes('=') && next !== undefined && /^-\d|^-\.\d/.test(next)) {
      joined.push(`${args[i]}=${next}`);
      i++;
    } else joined.push(args[i]);
  }
  try {
    return parseArgs({ args: joined, options, allowPositionals: true, strict: true });
  } catch (error) {
    throw new CliError('', (error as Error).message.split('\n')[0]);
  }
}

/** Reads `X,Y` as two finite numbers. */
export function parsePoint(text: string | undefined, flag: string): [number, number] {
  const parts = (text ?? '').split(',').map((part) => Number(part.trim()));
  if (text === undefined || parts.length !== 2 || !parts.every(Number.isFinite)) {
    throw new CliError('', `${flag} needs X,Y (two finite numbers, image pixels)`, 'BAD_COORDINATES');
  }
  return [parts[0], parts[1]];
}

/** Reads a finite number flag. */
export function parseNumber(text: string | undefined, flag: string, fallback?: number): number {
  if (text === undefined) {
    if (fallback === undefined) throw new CliError('', `${flag} is required`);
    return fallback;
  }
  const value = Number(text);
  if (!Number.isFinite(value)) throw new CliError('', `${flag} needs a finite number, got "${text}"`);
  return value;
}
