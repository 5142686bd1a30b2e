import { defineConfig } from 'vitest/config';
import { fileURLToPath } from 'node:url';

// The browser suite: `npx vitest run --config packages/web/e2e/vitest.config.ts` (from the repo root).
export default defineConfig({
  root: fileURLToPath(new URL('..', import.meta.url)),
  test: {
    include: ['e2e/**/*.e2e.ts'],
    testTimeout: 90_000,
    hookTimeout: 90_000,
    fileParallelism: false,
    pool: 'forks',
  },
});
