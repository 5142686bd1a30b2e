// Core is pure TypeScript over plain data: no node: imports, no DOM, no process — so the same code
// runs in the browser's worker and in the CLI. This test enforces that layering.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const source = fileURLToPath(new URL('../../src', import.meta.url));

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : path.endsWith('.ts') ? [path] : [];
  });
}

describe('packages/core/src is pure', () => {
  const forbidden = [
    [/from ['"]node:/, 'a node: import'],
    [/from ['"](fs|path|os|child_process|sharp)['"]/, 'a node module import'],
    [/\bprocess\.(env|argv|exit|stdout|stderr)/, 'process'],
    [/\b(document|window|localStorage)\./, 'the DOM'],
  ] as const;
  for (const file of files(source)) {
    it(relative(source, file), () => {
      const text = readFileSync(file, 'utf8').replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
      for (const [pattern, what] of forbidden) expect(pattern.test(text), `${what} in ${relative(source, file)}`).toBe(false);
    });
  }
});
