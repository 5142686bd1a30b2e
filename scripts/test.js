// `npm test`: installs what is needed on a fresh machine, then runs every test: the type check (sources,
// tests and benches), the unit and CLI tests (vitest), then the editor's end-to-end tests in Debian's Chromium.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { ensureInstalled, root } from './ensureInstalled.js';

const chromium = ensureInstalled({ browser: true });
const vitest = resolve(root, 'node_modules/vitest/vitest.mjs');
const run = (args, env = {}) => spawnSync(process.execPath, [vitest, 'run', ...args], { cwd: root, stdio: 'inherit', env: { ...process.env, ...env } }).status ?? 1;

const tsc = resolve(root, 'node_modules/typescript/bin/tsc');
let status = spawnSync(process.execPath, [tsc, '-p', 'tsconfig.json', '--noEmit'], { cwd: root, stdio: 'inherit' }).status ?? 1;
status = run([]) || status;
const e2eConfig = resolve(root, 'packages/web/e2e/vitest.config.ts');
if (existsSync(e2eConfig)) {
  if (!chromium) {
    console.error('hone: Chromium is not installed, so the editor tests cannot run');
    status ||= 1;
  } else {
    status = run(['--config', e2eConfig], { CHROMIUM_PATH: chromium }) || status;
  }
}
process.exit(status);
