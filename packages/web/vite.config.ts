import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('.', import.meta.url));

// Static site: the pipeline runs in a module worker in the page, no server does any work.
export default defineConfig({
  root,
  base: './',
  worker: { format: 'es' },
  server: { fs: { allow: [fileURLToPath(new URL('../..', import.meta.url))] } },
  build: { outDir: 'dist', emptyOutDir: true, target: 'es2022' },
  clearScreen: false,
  logLevel: 'warn',
});
